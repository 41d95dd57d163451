/// Calibrates the human-ureter secant shear modulus table (configs/materials/ureter_fung.csv)
/// against thesis chapter 3, using the independent 1D finite-strain tube of
/// axisymmetric_tube_1d.hpp. Usage: calibrate_ureter_fung <output.csv>; the comparison goes to
/// stdout. Regenerate with configs/materials/calibrate_ureter_fung.sh.
///
/// The thesis's Yin et al. points are not in its text, so the shape is Fung's law (Eq 1.1):
/// dT/dlambda = alpha (T + beta), T(1) = 0, so T(eps) = beta (exp(alpha eps) - 1), and the table
/// holds G = T / (2 (1 + nu) eps) against the equivalent strain (Eq 3.24 gives eps_eq = eps in
/// uniaxial stress).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "support/axisymmetric_tube_1d.hpp"

namespace {

using urosim::reference::solve_tube_1d;
using urosim::reference::Tube1D;
using urosim::reference::TubeLoad;
using urosim::reference::TubeSolution;

constexpr double kRi = 0.2, kRo = 0.3, kNu = 0.35;
constexpr double kLinearYoung = 50000;  // the thesis's 5 kPa wall (L.1086)
constexpr double kThesisNodeArea = 0.008;
// errata.md: the thesis's 2024 outer nodes on a 0.6 cm x 8 cm tube have 0.00745 cm^2 each, not the
// 0.008 it divides by, so a 1D pressure of force / 0.00745 is what its nodal forces applied.
const double kNodeArea = std::numbers::pi * 0.6 * 8 / 2024;
constexpr double kCrossoverForce = 50, kRatioForce = 70;
// L.1330: the thesis compared its nonlinear tube up to 130 dyn per node. The fitted law must keep
// a smooth equilibrium there, or the table would be ill-posed where the thesis used it.
constexpr double kWellPosedForce = 130;
// L.1281: 70 dyn, 0.11 cm linear against 0.085 cm nonlinear.
constexpr double kTargetRatio = 0.085 / 0.11;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double fung_secant_shear(double alpha, double beta, double eps) {
  const double young = eps == 0 ? alpha * beta : beta * std::expm1(alpha * eps) / eps;
  return young / (2 * (1 + kNu));
}

// Finer near 0, where the small loads live; 0.4 covers the chapter-3 tube (about 0.27 at 130 dyn)
// with margin. The end is kept low on purpose: beyond it the table clamps, and the 3D explicit
// step scales with 1 / sqrt(max G), which grows like exp(alpha eps) / eps.
std::vector<double> table_strains() {
  std::vector<double> e;
  for (int i = 0; i < 40; ++i)
    e.push_back(0.0025 * i);
  for (int j = 0; j <= 60; ++j)
    e.push_back(0.1 + 0.005 * j);
  return e;
}

Tube1D linear_tube() {
  Tube1D t;
  t.inner_radius = kRi;
  t.outer_radius = kRo;
  t.poisson = kNu;
  t.shear_modulus = kLinearYoung / (2 * (1 + kNu));
  return t;
}

// The fit uses the table itself, not the closed form, so the achieved values are the CSV's.
Tube1D fung_tube(double alpha, double beta) {
  Tube1D t = linear_tube();
  t.table_strain = table_strains();
  for (double e : t.table_strain)
    t.table_shear_modulus.push_back(fung_secant_shear(alpha, beta, e));
  return t;
}

TubeSolution solve_at_force(const Tube1D& tube, double force_per_node, double guess = 0,
                            bool profile = false) {
  TubeLoad load;
  load.outer_pressure = force_per_node / kNodeArea;
  load.outer_dead = true;  // constant nodal forces: force per reference area
  return solve_tube_1d(tube, load, guess, profile);
}

/// Brent's method for f(x) = 0 on a sign-changing [a, b].
double brent_root(const std::function<double(double)>& f, double a, double b, double fa, double fb,
                  double xtol) {
  double c = a, fc = fa, d = b - a, e = d;
  for (int it = 0; it < 100; ++it) {
    if ((fb > 0) == (fc > 0)) {
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol = xtol + 2e-16 * std::abs(b), m = 0.5 * (c - b);
    if (std::abs(m) <= tol || fb == 0) return b;
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      const double s = fb / fa;
      double p, q;
      if (a == c) {
        p = 2 * m * s;
        q = 1 - s;
      } else {
        const double qq = fa / fc, rr = fb / fc;
        p = s * (2 * m * qq * (qq - rr) - (b - a) * (rr - 1));
        q = (qq - 1) * (rr - 1) * (s - 1);
      }
      if (p > 0) q = -q;
      p = std::abs(p);
      if (2 * p < std::min(3 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = e = m;
      }
    } else {
      d = e = m;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol ? d : (m > 0 ? tol : -tol);
    fb = f(b);
  }
  return b;
}

/// Golden-section minimum of f on [lo, hi] (f may be +inf where infeasible).
double golden_min(const std::function<double(double)>& f, double lo, double hi, double xtol) {
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = f(x1), f2 = f(x2);
  while (hi - lo > xtol) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = f(x2);
    }
  }
  return 0.5 * (lo + hi);
}

struct Linear {
  double u50 = 0, u70 = 0;    // outer displacements (negative: inward)
  double ri50 = 0, ri70 = 0;  // deformed inner radii: shooting guesses
};

struct Eval {
  bool feasible = false;
  std::string why;
  double u50 = kNaN, u70 = kNaN, r1 = kNaN, r2 = kNaN;
  double cost() const {
    return feasible ? r1 * r1 + r2 * r2 : std::numeric_limits<double>::infinity();
  }
};

/// The two conditions' residuals: (i) u_nl(50)/u_lin(50) - 1, (ii) u_nl(70)/u_lin(70) - 0.085/0.11.
Eval evaluate(double alpha, double beta, const Linear& lin) {
  Eval ev;
  const Tube1D t = fung_tube(alpha, beta);
  const TubeSolution s50 = solve_at_force(t, kCrossoverForce, lin.ri50);
  const TubeSolution s70 = s50.converged ? solve_at_force(t, kRatioForce, lin.ri70) : s50;
  const TubeSolution s130 =
      s70.converged ? solve_at_force(t, kWellPosedForce, kRi + s70.u_inner) : s70;
  ev.feasible = s50.converged && s70.converged && s130.converged;
  if (!ev.feasible) {
    ev.why = !s50.converged ? s50.failure : !s70.converged ? s70.failure : s130.failure;
    return ev;
  }
  ev.u50 = s50.u_outer;
  ev.u70 = s70.u_outer;
  ev.r1 = ev.u50 / lin.u50 - 1;
  ev.r2 = ev.u70 / lin.u70 - kTargetRatio;
  return ev;
}

/// Condition (i) alone: the beta at which the nonlinear wall meets the linear one at 50 dyn.
double crossover_beta(double alpha, const Linear& lin) {
  auto f = [&](double log_e0) {
    const TubeSolution s =
        solve_at_force(fung_tube(alpha, std::exp(log_e0) / alpha), kCrossoverForce, lin.ri50);
    return s.converged ? s.u_outer / lin.u50 - 1 : kNaN;  // > 0: softer than linear
  };
  // A stiffening law must start softer than the linear wall to meet it at 50 dyn: E0 < 50000.
  double hi = std::log(kLinearYoung), fhi = f(hi);
  double lo = hi - std::log(2.0), flo = f(lo);
  while (std::isfinite(flo) && flo <= 0 && lo > 0) {
    hi = lo;
    fhi = flo;
    lo -= std::log(2.0);
    flo = f(lo);
  }
  if (!std::isfinite(flo) || !std::isfinite(fhi) || (flo > 0) == (fhi > 0)) return kNaN;
  return std::exp(brent_root(f, lo, hi, flo, fhi, 1e-12)) / alpha;
}

std::string fmt(const char* f, double v) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <output.csv>\n", argv[0]);
    return 2;
  }
  const Tube1D lin_tube = linear_tube();
  Linear lin;
  {
    const TubeSolution s50 = solve_at_force(lin_tube, kCrossoverForce);
    const TubeSolution s70 = solve_at_force(lin_tube, kRatioForce);
    if (!s50.converged || !s70.converged) {
      std::fprintf(stderr, "linear 1D tube failed: %s %s\n", s50.failure.c_str(),
                   s70.failure.c_str());
      return 1;
    }
    lin = {s50.u_outer, s70.u_outer, kRi + s50.u_inner, kRi + s70.u_inner};
  }

  std::printf("1D finite-strain tube, plane strain, Ri %.2f Ro %.2f cm, nu %.2f; dead external\n",
              kRi, kRo, kNu);
  std::printf("pressure = force per node / %.6f cm^2 (errata: the thesis's node area)\n\n",
              kNodeArea);
  std::printf("Linear 1D wall (E = %.0f Ba): u_outer(50 dyn) = %.5f, u_outer(70 dyn) = %.5f cm\n",
              kLinearYoung, -lin.u50, -lin.u70);

  // (i) and (ii) together are out of reach: with (i), u_nl(50) = u_lin(50), and the wall still
  // moves further in under more load, so u_nl(70)/u_lin(70) >= u_lin(50)/u_lin(70). The thesis's
  // 3D linear wall grew 0.079 -> 0.115 from 50 to 70 dyn; the 1D finite-strain one stiffens more.
  const double ratio_bound = lin.u50 / lin.u70;
  std::printf(
      "Conditions: (i) u_nl(50) = u_lin(50); (ii) u_nl(70)/u_lin(70) = %.4f. With (i), (ii) is "
      "bounded below by u_lin(50)/u_lin(70) = %.4f: %s\n",
      kTargetRatio, ratio_bound, kTargetRatio >= ratio_bound ? "reachable" : "NOT reachable");
  const double wa = 1 / lin.u50, wb = 1 / lin.u70;
  const double u_lock = (wa + kTargetRatio * wb) / (wa * wa + wb * wb);
  std::printf(
      "Unconstrained least squares runs to alpha -> inf (a wall that locks between 50 and 70 dyn; "
      "residuals %+.4f, %+.4f)\n\n",
      u_lock * wa - 1, u_lock * wb - kTargetRatio);

  // Why it cannot go there: a steep secant G(eps_eq) under hoop compression loses radial
  // monotonicity (dT_rr/dlr <= 0), and then the 1D tube has no smooth equilibrium.
  std::printf(
      "Along (i): alpha, beta (Ba), u_nl(70)/u_lin(70), u_nl(70)/u_nl(50), smooth up to %.0f "
      "dyn?\n",
      kWellPosedForce);
  for (double a : {5.0, 10.0, 15.0, 20.0, 25.0, 30.0}) {
    const double b = crossover_beta(a, lin);
    const Eval ev = std::isfinite(b) ? evaluate(a, b, lin) : Eval{};
    const Tube1D t = fung_tube(a, b);
    const TubeSolution s70 =
        std::isfinite(b) ? solve_at_force(t, kRatioForce, lin.ri70) : TubeSolution{};
    std::printf("  %5.1f  %10.4g  %s  %s  %s\n", a, b, fmt("%.4f", s70.u_outer / lin.u70).c_str(),
                fmt("%.4f", s70.u_outer / (lin.u50)).c_str(),
                !std::isfinite(b) ? "no smooth solution at 50 dyn"
                : ev.feasible     ? "yes"
                                  : ("no: " + ev.why).c_str());
  }

  // Least squares on (i), (ii), restricted to laws with a smooth 1D equilibrium at 50, 70 and 130
  // dyn. For each alpha the best E0 = alpha beta (feasible E0 form [E0_min, inf): a stiffer start
  // keeps the strains, and so the instability, lower), then the best alpha.
  auto best_e0 = [&](double alpha) {
    return std::exp(golden_min(
        [&](double log_e0) { return evaluate(alpha, std::exp(log_e0) / alpha, lin).cost(); },
        std::log(300.0), std::log(kLinearYoung), 1e-4));
  };
  const double alpha = golden_min([&](double a) { return evaluate(a, best_e0(a) / a, lin).cost(); },
                                  5.0, 40.0, 1e-3);
  const double beta = best_e0(alpha) / alpha;
  const Eval fit = evaluate(alpha, beta, lin);
  if (!fit.feasible) {
    std::fprintf(stderr, "least squares ended on an infeasible law: %s\n", fit.why.c_str());
    return 1;
  }
  const Tube1D nl = fung_tube(alpha, beta);

  // Where the fitted wall meets the linear one.
  auto gap = [&](double f) {
    return solve_at_force(nl, f).u_outer / solve_at_force(lin_tube, f).u_outer - 1;
  };
  double crossover_force = kNaN;
  if ((gap(5) > 0) != (gap(kRatioForce) > 0))
    crossover_force = brent_root(gap, 5, kRatioForce, gap(5), gap(kRatioForce), 1e-3);

  // Where the 1D solution gives out, for either wall: 10 dyn steps, then to 0.5 dyn.
  auto first_failure = [&](const Tube1D& t, std::string& why) {
    for (double f = 10; f <= 300 + 1e-9; f += 10) {
      const TubeSolution s = solve_at_force(t, f);
      if (s.converged) continue;
      double good = f - 10, bad = f;
      why = s.failure;
      while (bad - good > 0.5) {
        const double mid = 0.5 * (good + bad);
        const TubeSolution sm = solve_at_force(t, mid);
        if (sm.converged) {
          good = mid;
        } else {
          bad = mid;
          why = sm.failure;
        }
      }
      return good;
    }
    return kNaN;
  };
  std::string why_lin, why_nl;
  const double stop_lin = first_failure(lin_tube, why_lin);
  const double stop_nl = first_failure(nl, why_nl);
  std::string stops;
  stops += std::isnan(stop_lin) ? "linear wall: smooth 1D solution at every load to 300 dyn; "
                                : "linear wall: 1D solution to " + fmt("%.1f", stop_lin) +
                                      " dyn, then " + why_lin + "; ";
  stops += std::isnan(stop_nl)
               ? "fitted wall: smooth 1D solution at every load to 300 dyn"
               : "fitted wall: smooth 1D solution to " + fmt("%.1f", stop_nl) +
                     " dyn per node; above it the secant law loses radial monotonicity "
                     "(dT_rr/dlr <= 0 under hoop compression) and no smooth equilibrium exists";

  std::printf("\nFit (least squares on (i), (ii), smooth 1D equilibrium to %.0f dyn):\n",
              kWellPosedForce);
  std::printf("  alpha = %.6g, beta = %.6g Ba (E0 = alpha beta = %.6g Ba, G0 = %.6g Ba)\n", alpha,
              beta, alpha * beta, fung_secant_shear(alpha, beta, 0));
  std::printf("  (i)  u_nl(50)/u_lin(50) = %.4f (target 1, residual %+.4f)\n", fit.u50 / lin.u50,
              fit.r1);
  std::printf("  (ii) u_nl(70)/u_lin(70) = %.4f (target %.4f, residual %+.4f)\n", fit.u70 / lin.u70,
              kTargetRatio, fit.r2);
  std::printf("  the fitted wall meets the linear one at %s dyn per node\n",
              fmt("%.1f", crossover_force).c_str());
  std::printf("  where the fit stops: %s\n\n", stops.c_str());

  // Comparison table. Displacements are inward magnitudes (cm), as the thesis prints them.
  struct Row {
    double force, thesis_lin, thesis_nl;
  };
  const std::vector<Row> rows = {{20, 0.0254, 0.055}, {30, 0.04538, kNaN}, {50, 0.07897, 0.078},
                                 {70, 0.115, 0.085},  {90, 0.1518, 0.097}, {120, kNaN, 0.1}};
  std::ostringstream table;
  table
      << "| force/node (dyn) | P thesis (Ba) | P 1D (Ba) | thesis linear (T3.3) | thesis nonlinear "
         "(T3.4) | thesis nl/lin | 1D linear | 1D fitted | 1D fitted/linear | 1D fitted r(Ri) | "
         "1D fitted max eps_eq | Lame plane strain | 3.3.3 method, fitted table |\n";
  table << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    const double p1d = r.force / kNodeArea;
    const TubeSolution sl = solve_at_force(lin_tube, r.force, 0, true);
    const TubeSolution sn = solve_at_force(nl, r.force, 0, true);
    const auto it = urosim::reference::thesis_iterative_method(
        kRi, kRo, kNu, [&](double e) { return nl.shear_modulus_at(e); }, 0, p1d);
    const double lame =
        urosim::reference::lame_plane_strain(kRi, kRo, kLinearYoung, kNu, 0, p1d, kRo);
    table << "| " << fmt("%.0f", r.force) << " | " << fmt("%.0f", r.force / kThesisNodeArea)
          << " | " << fmt("%.0f", p1d) << " | " << fmt("%.4f", r.thesis_lin) << " | "
          << fmt("%.3f", r.thesis_nl) << " | " << fmt("%.3f", r.thesis_nl / r.thesis_lin) << " | "
          << fmt("%.4f", -sl.u_outer) << " | "
          << (sn.converged ? fmt("%.4f", -sn.u_outer) : std::string("none (unstable)")) << " | "
          << fmt("%.3f", sn.u_outer / sl.u_outer) << " | " << fmt("%.4f", kRi + sn.u_inner) << " | "
          << fmt("%.3f", sn.converged ? sn.max_equivalent_strain : kNaN) << " | "
          << fmt("%.4f", -lame) << " | "
          << (it.lumen_closed ? std::string("lumen closed") : fmt("%.4f", -it.u_outer)) << " |\n";
  }
  std::printf(
      "Outer radial displacement, inward, cm. At 70 dyn the thesis's nonlinear value is L.1281's "
      "0.085 (its linear one there 0.11; Table 3.3: 0.115).\n%s\n",
      table.str().c_str());

  const std::vector<double> strains = table_strains();
  std::printf("Table: %zu rows, eps_eq 0..%.2f; G from %.6g to %.6g Ba (linear wall: %.6g Ba)\n",
              strains.size(), strains.back(), fung_secant_shear(alpha, beta, 0),
              fung_secant_shear(alpha, beta, strains.back()), kLinearYoung / (2 * (1 + kNu)));

  std::ofstream out(argv[1]);
  if (!out) {
    std::fprintf(stderr, "cannot write %s\n", argv[1]);
    return 1;
  }
  out << "# Human ureter wall: secant shear modulus against equivalent strain (thesis 3.3.2).\n"
         "# Regenerate: configs/materials/calibrate_ureter_fung.sh (tests/support/"
         "calibrate_ureter_fung.cpp)\n"
         "# Law: Fung (Eq 1.1) uniaxial T = beta (exp(alpha eps) - 1); G = T / (2 (1 + nu) eps), "
         "G(0) = alpha beta / (2 (1 + nu)); E = 2 G (1 + nu), nu fixed\n"
      << "# alpha = " << fmt("%.6g", alpha) << ", beta = " << fmt("%.6g", beta)
      << " Ba, nu = " << fmt("%.2f", kNu) << " (E0 = alpha beta = " << fmt("%.6g", alpha * beta)
      << " Ba)\n"
      << "# eps_eq: Eq 3.24 on the Green-Lagrange strain; linear interpolation, clamped beyond the "
         "last row\n"
         "# Calibrated with the 1D finite-strain plane-strain tube (tests/support/"
         "axisymmetric_tube_1d.hpp): Ri 0.2, Ro 0.3 cm,\n"
         "#   dead external pressure = force per node / 0.00745 cm^2, against the linear wall E = "
         "50000 Ba; least squares on\n"
      << "#   (i) u_nl / u_lin = 1 at 50 dyn/node: achieved " << fmt("%.4f", fit.u50 / lin.u50)
      << " (residual " << fmt("%+.4f", fit.r1) << "; the walls meet at "
      << fmt("%.1f", crossover_force) << " dyn)\n"
      << "#   (ii) u_nl / u_lin = 0.085 / 0.11 = " << fmt("%.4f", kTargetRatio)
      << " at 70 dyn/node (L.1281): achieved " << fmt("%.4f", fit.u70 / lin.u70) << " (residual "
      << fmt("%+.4f", fit.r2) << ")\n"
      << "#   (i) and (ii) cannot both hold in 1D: (i) bounds (ii) below by u_lin(50) / u_lin(70) "
         "= "
      << fmt("%.4f", ratio_bound) << ";\n"
      << "#   the least squares is restricted to laws with a smooth 1D equilibrium at 50, 70 and "
         "130 dyn (L.1330's range)\n"
      << "# Fit stops: " << stops << "\n"
      << "equivalent_strain,shear_modulus_Ba\n";
  for (double e : strains) {
    out << fmt("%.4f", e) << "," << fmt("%.10g", fung_secant_shear(alpha, beta, e)) << "\n";
  }
  return out ? 0 : 1;
}
