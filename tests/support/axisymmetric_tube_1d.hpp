#pragma once
/// Reference solutions for the thick-walled tube of thesis chapter 3: the Lame formulas
/// (validation.md), the thesis's iterative method (3.3.3), and an independent 1D axisymmetric
/// plane-strain finite-strain solution of the static law of Eq 2.45.
///
/// The 1D solution shares no code with solid/ on purpose: it is the yardstick for the 3D kernels,
/// so a mistake there must not be able to reappear here.
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace urosim::reference {

// ---------------------------------------------------------------------------------------------
// Lame (small strain). Pressures are positive when compressive; u < 0 is inward.

inline double lame_open_ended(double ri, double ro, double young, double nu, double pi, double po,
                              double r) {
  const double a = ro * ro - ri * ri;
  return (1 - nu) / young * (pi * ri * ri - po * ro * ro) / a * r +
         (1 + nu) / young * (pi - po) * ri * ri * ro * ro / (a * r);
}

inline double lame_plane_strain(double ri, double ro, double young, double nu, double pi, double po,
                                double r) {
  const double a = ro * ro - ri * ri;
  return (1 + nu) / young *
         ((1 - 2 * nu) * (pi * ri * ri - po * ro * ro) / a * r +
          (pi - po) * ri * ri * ro * ro / (a * r));
}

// ---------------------------------------------------------------------------------------------
// The law of Eq 2.45 for a diagonal F = diag(lr, lt, 1), with the volumetric coefficient
// E / (1 - 2 nu) (errata.md: E / (1 + 2 nu) breaks small-strain consistency with Hooke's law).

struct DiagonalStress {
  double rr = 0, tt = 0, zz = 0;
};

inline DiagonalStress eq245_stress(double lr, double lt, double shear_modulus, double nu) {
  const double two_g = 2 * shear_modulus;
  const double three_k = two_g * (1 + nu) / (1 - 2 * nu);
  const double j23 = std::cbrt(lr * lt * lr * lt);
  const double vol = three_k / j23 * 0.5 * (j23 - 1);
  auto dev = [&](double l) { return two_g / j23 * 0.5 * (l * l / j23 - 1); };
  return {dev(lr) + vol, dev(lt) + vol, dev(1.0) + vol};
}

/// Eq 3.24 on the Green-Lagrange strain (errata.md's reading), no shear for a diagonal F.
inline double equivalent_strain(double lr, double lt, double nu) {
  const double e11 = 0.5 * (lr * lr - 1), e22 = 0.5 * (lt * lt - 1), e33 = 0;
  const double s =
      (e11 - e22) * (e11 - e22) + (e22 - e33) * (e22 - e33) + (e11 - e33) * (e11 - e33);
  return std::sqrt(0.5 * s) / (1 + nu);
}

/// Piecewise-linear, clamped: the same reading of a modulus table as solid/materials, written
/// again here so that the reference does not lean on the code it checks.
inline double interpolate_clamped(const std::vector<double>& x, const std::vector<double>& y,
                                  double at) {
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const auto hi = std::upper_bound(x.begin(), x.end(), at);
  const std::size_t k = static_cast<std::size_t>(hi - x.begin());
  const double w = (at - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] + w * (y[k] - y[k - 1]);
}

// ---------------------------------------------------------------------------------------------
// 1D finite-strain tube.

struct TubeLoad {
  double inner_pressure = 0;  ///< Ba, pushes the inner surface outward
  double outer_pressure = 0;  ///< Ba, pushes the outer surface inward
  bool inner_dead = false;    ///< false: Cauchy (follower) traction; true: force per reference area
  bool outer_dead = false;
};

struct Tube1D {
  double inner_radius = 0.2;  ///< reference Ri (cm)
  double outer_radius = 0.3;  ///< reference Ro (cm)
  double shear_modulus = 0;   ///< constant G (Ba), used when the table is empty
  double poisson = 0.35;
  /// Secant shear modulus against equivalent strain; when non-empty it replaces shear_modulus.
  std::vector<double> table_strain, table_shear_modulus;
  int steps = 2000;  ///< RK4 steps across the wall

  double shear_modulus_at(double eps_eq) const {
    if (table_strain.empty()) return shear_modulus;
    return interpolate_clamped(table_strain, table_shear_modulus, eps_eq);
  }
  double small_strain_shear_modulus() const { return shear_modulus_at(0.0); }
  DiagonalStress stress(double lr, double lt) const {
    return eq245_stress(lr, lt, shear_modulus_at(equivalent_strain(lr, lt, poisson)), poisson);
  }
};

struct TubeProfile {
  std::vector<double> R, r, radial_stress, hoop_stress, radial_stretch, equivalent_strain;
};

struct TubeSolution {
  bool converged = false;
  std::string failure;                                         ///< why not, when !converged
  double u_inner = std::numeric_limits<double>::quiet_NaN();   ///< r(Ri) - Ri
  double u_outer = std::numeric_limits<double>::quiet_NaN();   ///< r(Ro) - Ro
  double residual = std::numeric_limits<double>::quiet_NaN();  ///< outer traction error (Ba)
  double max_equivalent_strain = 0;  ///< over the wall with a profile, else at the two surfaces
  /// min over the profile of dT_rr/dlr (Ba); > 0 means the solution is on a monotone branch
  double min_radial_tangent = std::numeric_limits<double>::quiet_NaN();
  int shooting_evaluations = 0;
  TubeProfile profile;
};

namespace detail {

/// Solves T_rr(lr, lt) = target for lr. T_rr -> -inf as lr -> 0 and -> +inf as lr -> inf, so a
/// bracket always exists; Newton with a finite-difference slope (the table makes G depend on lr,
/// and its kinks make an analytic slope no better), falling back to bisection inside the bracket.
inline bool radial_stretch(const Tube1D& tube, double lt, double target, double guess, double& lr) {
  double lo = 0, hi = std::numeric_limits<double>::infinity();
  double x = guess > 0 ? guess : 1.0;
  for (int it = 0; it < 200; ++it) {
    const double fx = tube.stress(x, lt).rr - target;
    if (fx == 0) {
      lr = x;
      return true;
    }
    if (fx < 0) lo = std::max(lo, x);
    if (fx > 0) hi = std::min(hi, x);
    const double h = 1e-7 * x;
    const double slope = (tube.stress(x + h, lt).rr - target - fx) / h;
    double next = slope > 0 ? x - fx / slope : std::numeric_limits<double>::quiet_NaN();
    if (!(next > lo && next < hi)) {
      if (std::isinf(hi))
        next = 2 * x;
      else if (lo == 0)
        next = 0.5 * x;
      else
        next = 0.5 * (lo + hi);
    }
    if (std::abs(next - x) <= 4 * std::numeric_limits<double>::epsilon() * x ||
        (std::isfinite(hi) && hi - lo <= 4 * std::numeric_limits<double>::epsilon() * hi)) {
      lr = next;
      return std::isfinite(lr) && lr > 0;
    }
    x = next;
  }
  return false;
}

struct Integration {
  bool ok = false;
  std::string failure;
  double r_outer = 0, trr_outer = 0, max_eps = 0;
  double min_tangent = std::numeric_limits<double>::infinity();
};

/// A smooth solution moves lr by about |dlr/dR| h per stage (even near a turning point, where it
/// goes like sqrt(h)); switching to another root of T_rr(lr) = T moves it by ~0.1.
inline constexpr double kMaxStretchChange = 0.02;

/// dT_rr/dlr at fixed lt: where it is <= 0 the secant law has lost radial monotonicity (a steeply
/// stiffening G(eps_eq) under hoop compression does this: raising lr raises eps_eq and with it the
/// compressive part of the stress).
inline double radial_tangent(const Tube1D& tube, double lr, double lt) {
  const double h = 1e-6 * lr;
  return (tube.stress(lr + h, lt).rr - tube.stress(lr - h, lt).rr) / (2 * h);
}

/// RK4 in the reference radius R on (r, T_rr): dr/dR = lr, dT_rr/dR = lr (T_tt - T_rr) / r, which
/// is dT_rr/dr + (T_rr - T_tt)/r = 0 (equilibrium in the current configuration) times dr/dR.
inline Integration integrate(const Tube1D& tube, double r_inner, double trr_inner,
                             TubeProfile* profile) {
  Integration out;
  const int n = tube.steps;
  const double h = (tube.outer_radius - tube.inner_radius) / n;
  double last_lr = 1.0;
  bool have_last = false;
  double jump_lt = 0, jump_from = 0, jump_to = 0;
  auto rhs = [&](double R, double r, double t, double& dr, double& dt, DiagonalStress* s_out,
                 double* lr_out) -> bool {
    if (!(r > 0)) return false;
    const double lt = r / R;
    double lr = 0;
    if (!radial_stretch(tube, lt, t, last_lr, lr)) return false;
    if (have_last && std::abs(lr - last_lr) > kMaxStretchChange) {
      jump_lt = lt;
      jump_from = last_lr;
      jump_to = lr;
      return false;
    }
    have_last = true;
    last_lr = lr;
    const DiagonalStress s = tube.stress(lr, lt);
    dr = lr;
    dt = lr * (s.tt - s.rr) / r;
    if (s_out) *s_out = s;
    if (lr_out) *lr_out = lr;
    return std::isfinite(dr) && std::isfinite(dt);
  };
  auto record = [&](double R, double r, double t) -> bool {
    double dr, dt, lr;
    DiagonalStress s;
    if (!rhs(R, r, t, dr, dt, &s, &lr)) return false;
    const double eps = equivalent_strain(lr, r / R, tube.poisson);
    out.max_eps = std::max(out.max_eps, eps);
    if (profile) out.min_tangent = std::min(out.min_tangent, radial_tangent(tube, lr, r / R));
    if (profile) {
      profile->R.push_back(R);
      profile->r.push_back(r);
      profile->radial_stress.push_back(s.rr);
      profile->hoop_stress.push_back(s.tt);
      profile->radial_stretch.push_back(lr);
      profile->equivalent_strain.push_back(eps);
    }
    return true;
  };
  double r = r_inner, t = trr_inner;
  if (!record(tube.inner_radius, r, t)) {
    out.failure = "no radial stretch satisfies the inner traction";
    return out;
  }
  for (int k = 0; k < n; ++k) {
    const double R = tube.inner_radius + k * h;
    double k1r, k1t, k2r, k2t, k3r, k3t, k4r, k4t;
    const bool ok =
        rhs(R, r, t, k1r, k1t, nullptr, nullptr) &&
        rhs(R + 0.5 * h, r + 0.5 * h * k1r, t + 0.5 * h * k1t, k2r, k2t, nullptr, nullptr) &&
        rhs(R + 0.5 * h, r + 0.5 * h * k2r, t + 0.5 * h * k2t, k3r, k3t, nullptr, nullptr) &&
        rhs(R + h, r + h * k3r, t + h * k3t, k4r, k4t, nullptr, nullptr);
    if (!ok) {
      if (jump_from != 0) {
        out.failure = "the secant law loses radial monotonicity (dT_rr/dlr <= 0) near R = " +
                      std::to_string(R) + ", lt = " + std::to_string(jump_lt) +
                      ": no smooth equilibrium (lr would jump " + std::to_string(jump_from) +
                      " -> " + std::to_string(jump_to) + ")";
      } else {
        out.failure = "the wall state has no equilibrium stretch at R = " + std::to_string(R);
      }
      return out;
    }
    r += h / 6 * (k1r + 2 * k2r + 2 * k3r + k4r);
    t += h / 6 * (k1t + 2 * k2t + 2 * k3t + k4t);
    // The last step lands on Ro exactly, whatever the rounding of k * h.
    const double R_next = k + 1 == n ? tube.outer_radius : tube.inner_radius + (k + 1) * h;
    if ((profile || k + 1 == n) && !record(R_next, r, t)) {
      out.failure = "the wall state has no equilibrium stretch at R = " + std::to_string(R_next);
      return out;
    }
  }
  out.ok = true;
  out.r_outer = r;
  out.trr_outer = t;
  return out;
}

}  // namespace detail

/// Shooting on the deformed inner radius r(Ri): the inner traction fixes T_rr there, RK4 carries
/// the state to Ro, and the outer traction error is driven to zero (secant steps to bracket the
/// root, then Brent). `inner_radius_guess` <= 0 takes a Lame plane-strain guess. Where no smooth
/// equilibrium exists it says why instead (converged = false): the lumen would close, follower
/// inflation is past its limit pressure, or a steep table has lost radial monotonicity.
inline TubeSolution solve_tube_1d(const Tube1D& tube, const TubeLoad& load,
                                  double inner_radius_guess = 0, bool keep_profile = true) {
  TubeSolution sol;
  const double Ri = tube.inner_radius, Ro = tube.outer_radius;
  auto inner_traction = [&](double ri) {
    return load.inner_dead ? -load.inner_pressure * Ri / ri : -load.inner_pressure;
  };
  auto outer_traction = [&](double ro) {
    return load.outer_dead ? -load.outer_pressure * Ro / ro : -load.outer_pressure;
  };
  std::string last_failure;
  auto residual = [&](double ri, double& g) -> bool {
    ++sol.shooting_evaluations;
    if (!(ri > 0)) {
      last_failure = "the lumen closes (r(Ri) <= 0)";
      return false;
    }
    const detail::Integration it = detail::integrate(tube, ri, inner_traction(ri), nullptr);
    if (!it.ok) {
      last_failure = it.failure;
      return false;
    }
    g = it.trr_outer - outer_traction(it.r_outer);
    return std::isfinite(g);
  };

  double x0 = inner_radius_guess;
  if (!(x0 > 0)) {
    const double e0 = 2 * tube.small_strain_shear_modulus() * (1 + tube.poisson);
    x0 = Ri +
         lame_plane_strain(Ri, Ro, e0, tube.poisson, load.inner_pressure, load.outer_pressure, Ri);
    // Linear theory may close the lumen where finite strain does not; start from an open one.
    x0 = std::clamp(x0, 0.3 * Ri, 3 * Ri);
  }

  // Secant steps until the root is bracketed, each step capped and kept inside r > 0; a failed
  // integration pulls the step back towards the last good point.
  double a = 0, ga = 0, b = 0, gb = 0;
  bool bracketed = false;
  // A secant step below rounding means the root is already found: the residual's rounding noise
  // can keep both points on one side of it for ever.
  bool settled = false;
  auto secant_bracket = [&]() -> bool {
    // A guess beyond what the wall admits moves back towards the undeformed state.
    int retreat = 0;
    while (!residual(x0, ga) && retreat < 20) {
      x0 += 0.5 * (Ri - x0);
      ++retreat;
    }
    if (retreat == 20) return false;
    a = x0;
    b = x0 * (1 + 1e-4);
    if (!residual(b, gb)) {
      b = x0 * (1 - 1e-4);
      if (!residual(b, gb)) return false;
    }
    bracketed = (ga <= 0) != (gb <= 0) || ga == 0 || gb == 0;
    for (int it = 0; !bracketed && !settled && it < 40; ++it) {
      const double slope = (gb - ga) / (b - a);
      double step = -gb / slope;
      if (!std::isfinite(step) || step == 0) return false;
      step = std::clamp(step, -0.25 * Ri, 0.25 * Ri);
      double c = b + step;
      if (c <= 0) c = 0.5 * b;  // approach closure geometrically
      double gc = 0;
      int back = 0;
      while (!residual(c, gc) && back < 30) {
        c = b + 0.5 * (c - b);
        ++back;
      }
      if (back == 30) return false;
      settled = std::abs(c - b) <= 8 * std::numeric_limits<double>::epsilon() * b;
      a = b;
      ga = gb;
      b = c;
      gb = gc;
      bracketed = (ga <= 0) != (gb <= 0);
      if (!bracketed && !settled && b < 1e-4 * Ri) return false;
    }
    return bracketed || settled;
  };
  // Strongly stiffening tables defeat the secant search (the residual spans many decades): scan
  // r(Ri) and take the sign change nearest the guess.
  // Strongly stiffening tables defeat the secant search (the residual spans many decades, and
  // part of the range admits no smooth state): scan r(Ri), locate the edges of the admissible
  // stretches by bisection, and take the sign change nearest the guess.
  auto scan_bracket = [&]() -> bool {
    settled = false;
    constexpr int n = 200;
    const double lo = std::log(1e-3), hi = std::log(5.0);
    std::vector<double> xs(n + 1), gs(n + 1);
    std::vector<char> ok(n + 1);
    bool any_ok = false, monotonicity_lost = false;
    for (int k = 0; k <= n; ++k) {
      xs[k] = Ri * std::exp(lo + (hi - lo) * k / n);
      ok[k] = residual(xs[k], gs[k]);
      any_ok = any_ok || ok[k];
      if (!ok[k] && last_failure.find("monotonicity") != std::string::npos)
        monotonicity_lost = true;
    }
    double best = std::numeric_limits<double>::infinity();
    auto consider = [&](double xa, double fa, double xb, double fb) {
      if ((fa <= 0) == (fb <= 0)) return;
      const double dist = std::abs(std::log(0.5 * (xa + xb) / x0));
      if (dist < best) {
        best = dist;
        a = xa;
        ga = fa;
        b = xb;
        gb = fb;
      }
    };
    for (int k = 0; k < n; ++k) {
      if (ok[k] && ok[k + 1]) {
        consider(xs[k], gs[k], xs[k + 1], gs[k + 1]);
      } else if (ok[k] != ok[k + 1]) {
        double good = ok[k] ? xs[k] : xs[k + 1], bad = ok[k] ? xs[k + 1] : xs[k];
        const double g_good = ok[k] ? gs[k] : gs[k + 1];
        double g_edge = g_good;
        for (int it = 0; it < 40; ++it) {
          const double mid = 0.5 * (good + bad);
          double gm = 0;
          if (residual(mid, gm)) {
            good = mid;
            g_edge = gm;
          } else {
            bad = mid;
          }
        }
        consider(ok[k] ? xs[k] : good, ok[k] ? g_good : g_edge, ok[k] ? good : xs[k + 1],
                 ok[k] ? g_edge : g_good);
      }
    }
    if (!any_ok) {
      last_failure = "no r(Ri) in [1e-3 Ri, 5 Ri] admits a wall state: " + last_failure;
    } else if (!std::isfinite(best)) {
      last_failure = monotonicity_lost
                         ? "no smooth equilibrium: before the outer traction is met the secant law "
                           "loses radial monotonicity (dT_rr/dlr <= 0) inside the wall"
                     : load.outer_pressure >= load.inner_pressure
                         ? "no equilibrium for r(Ri) in [1e-3 Ri, 5 Ri] (the lumen would close)"
                         : "no equilibrium for r(Ri) in [1e-3 Ri, 5 Ri] (inflation past its limit "
                           "pressure)";
    }
    bracketed = std::isfinite(best);
    return bracketed;
  };
  if (!secant_bracket() && !scan_bracket()) {
    sol.failure = last_failure;
    return sol;
  }

  // Brent's method on [a, b].
  double c = a, gc = ga, d = b - a, e = d;
  for (int it = 0; bracketed && !settled && it < 200; ++it) {
    if ((gb > 0) == (gc > 0)) {
      c = a;
      gc = ga;
      d = e = b - a;
    }
    if (std::abs(gc) < std::abs(gb)) {
      a = b;
      b = c;
      c = a;
      ga = gb;
      gb = gc;
      gc = ga;
    }
    const double tol = 2 * std::numeric_limits<double>::epsilon() * std::abs(b);
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol || gb == 0) break;
    if (std::abs(e) >= tol && std::abs(ga) > std::abs(gb)) {
      const double s = gb / ga;
      double p, q;
      if (a == c) {
        p = 2 * m * s;
        q = 1 - s;
      } else {
        const double qq = ga / gc, rr = gb / gc;
        p = s * (2 * m * qq * (qq - rr) - (b - a) * (rr - 1));
        q = (qq - 1) * (rr - 1) * (s - 1);
      }
      if (p > 0) q = -q;
      p = std::abs(p);
      if (2 * p < std::min(3 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = d;
      }
    } else {
      d = m;
      e = d;
    }
    a = b;
    ga = gb;
    b += std::abs(d) > tol ? d : (m > 0 ? tol : -tol);
    if (!residual(b, gb)) {
      sol.failure = "integration failed inside the bracket: " + last_failure;
      return sol;
    }
  }

  TubeProfile profile;
  const detail::Integration fin =
      detail::integrate(tube, b, inner_traction(b), keep_profile ? &profile : nullptr);
  if (!fin.ok) {
    sol.failure = fin.failure;
    return sol;
  }
  sol.converged = true;
  sol.u_inner = b - Ri;
  sol.u_outer = fin.r_outer - Ro;
  sol.residual = fin.trr_outer - outer_traction(fin.r_outer);
  sol.max_equivalent_strain = fin.max_eps;
  if (keep_profile) sol.min_radial_tangent = fin.min_tangent;
  sol.profile = std::move(profile);
  return sol;
}

// ---------------------------------------------------------------------------------------------
// The thesis's iterative analytical method (3.3.3), errata.md's reading: P/steps per step, Young's
// modulus 2 G(e)(1 + nu) at the accumulated radial strain e = sum du / (r_o - r_i) (step 5, on
// the radii of the step), open-ended Lame per step on the updated radii, r_outer updated with
// u_oo (the thesis prints r_inner there).

struct IterativeResult {
  double u_inner = 0, u_outer = 0;  ///< u < 0 inward
  double radial_strain = 0;         ///< the accumulated e_r the last step looked up
  bool lumen_closed = false;        ///< r_inner reached 0: the method, unlike a wall, goes on
};

inline IterativeResult thesis_iterative_method(double ri, double ro, double nu,
                                               const std::function<double(double)>& shear_modulus,
                                               double pi, double po, int steps = 100) {
  IterativeResult res;
  double r_in = ri, r_out = ro, e = 0;
  for (int i = 0; i < steps; ++i) {
    const double young = 2 * shear_modulus(std::abs(e)) * (1 + nu);
    const double uii = lame_open_ended(r_in, r_out, young, nu, pi / steps, po / steps, r_in);
    const double uoo = lame_open_ended(r_in, r_out, young, nu, pi / steps, po / steps, r_out);
    e += (uoo - uii) / (r_out - r_in);
    r_in += uii;
    r_out += uoo;
    if (r_in <= 0) res.lumen_closed = true;
    res.u_inner += uii;
    res.u_outer += uoo;
  }
  res.radial_strain = e;
  return res;
}

}  // namespace urosim::reference
