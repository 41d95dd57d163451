// Centre lines: a C2 cubic spline through the points, arc-length tables, double-reflection frames.
#include "common/geometry/centerline.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/error.hpp"
#include "common/geometry/number_rows.hpp"

namespace urosim::geometry {

namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

// 8-point Gauss-Legendre on [-1, 1] (exact to degree 15).
constexpr std::array<double, 4> kGaussX = {0.1834346424956498, 0.5255324099163290,
                                           0.7966664774136267, 0.9602898564975363};
constexpr std::array<double, 4> kGaussW = {0.3626837833783620, 0.3137066458778873,
                                           0.2223810344533745, 0.1012285362903763};
constexpr int kFrameSteps = 16;   // double-reflection steps per spline piece
constexpr int kBendSamples = 32;  // curvature samples per piece before refining the tightest

// Derivative at u[0] of the polynomial through the (u[j], x[j]), in Lagrange form.
Vector3d end_derivative(const std::vector<double>& u, const std::vector<Vector3d>& x) {
  const std::size_t m = u.size();
  Vector3d d = Vector3d::Zero();
  double l0 = 0;
  for (std::size_t k = 1; k < m; ++k)
    l0 += 1.0 / (u[0] - u[k]);
  d += l0 * x[0];
  for (std::size_t j = 1; j < m; ++j) {
    double num = 1, den = 1;
    for (std::size_t k = 0; k < m; ++k) {
      if (k == j) continue;
      den *= u[j] - u[k];
      if (k != 0) num *= u[0] - u[k];
    }
    d += (num / den) * x[j];
  }
  return d;
}

// One double-reflection step (Wang et al. 2008, Algorithm 1) from frame `f` to the point `x1`
// with unit tangent `t1`: reflect in the plane bisecting the two points, then in the one that
// brings the reflected tangent onto t1. Errors in the chord's direction cancel to second order.
Frame reflect_step(const Frame& f, const Vector3d& x1, const Vector3d& t1) {
  Vector3d r = f.u, t = f.tangent;
  const Vector3d v1 = x1 - f.position;
  const double c1 = v1.squaredNorm();
  if (c1 > 0) {
    r -= (2.0 / c1) * v1.dot(r) * v1;
    t -= (2.0 / c1) * v1.dot(t) * v1;
  }
  const Vector3d v2 = t1 - t;
  const double c2 = v2.squaredNorm();
  if (c2 > 0) r -= (2.0 / c2) * v2.dot(r) * v2;
  r -= r.dot(t1) * t1;  // keep the frame orthonormal against round-off drift
  r.normalize();
  return Frame{x1, t1, r, t1.cross(r)};
}

}  // namespace

Centerline::Centerline(std::vector<Vector3d> points, const std::string& source,
                       const Vector3d& u_hint)
    : points_(std::move(points)), source_(source) {
  const int n = static_cast<int>(points_.size());
  UROSIM_CHECK(n >= 4, source_, ": a centre line needs at least 4 points (got ", n, ")");
  double size = 0;
  for (int i = 0; i < n; ++i) {
    UROSIM_CHECK(points_[i].allFinite(), source_, ": point ", i + 1, " is not finite");
    size = std::max(size, (points_[i] - points_[0]).norm());
  }
  // 1. Chord-length knots: the parameter follows the points' spacing, which avoids the loops and
  //    cusps a uniform parameter makes on unevenly spaced data.
  std::vector<double> knot(n, 0.0);
  for (int i = 0; i + 1 < n; ++i) {
    const double h = (points_[i + 1] - points_[i]).norm();
    UROSIM_CHECK(h > 1e-12 * size, source_, ": points ", i + 1, " and ", i + 2,
                 " are the same point (", points_[i].x(), ", ", points_[i].y(), ", ",
                 points_[i].z(), "); accepted: distinct consecutive points");
    knot[i + 1] = knot[i] + h;
  }
  // 2. End slopes from the quartic through the five end points (the cubic when there are only
  //    four): O(h^4), so the ends are no less accurate than the interior, and exact on straight
  //    ends.
  std::vector<Vector3d> m(n, Vector3d::Zero());
  {
    const int e = std::min(n, 5);
    std::vector<double> ul(e), uh(e);
    std::vector<Vector3d> xl(e), xh(e);
    for (int j = 0; j < e; ++j) {
      ul[j] = knot[j], xl[j] = points_[j];
      uh[j] = knot[n - 1 - j], xh[j] = points_[n - 1 - j];
    }
    m[0] = end_derivative(ul, xl);
    m[n - 1] = end_derivative(uh, xh);
  }
  // 3. Interior slopes from C2 continuity: a diagonally dominant tridiagonal system (Thomas).
  if (n > 2) {
    std::vector<double> lower(n, 0), diag(n, 1), upper(n, 0);
    std::vector<Vector3d> rhs(n, Vector3d::Zero());
    rhs[0] = m[0];
    rhs[n - 1] = m[n - 1];
    for (int i = 1; i + 1 < n; ++i) {
      const double hl = knot[i] - knot[i - 1], hr = knot[i + 1] - knot[i];
      lower[i] = hr;
      diag[i] = 2.0 * (hl + hr);
      upper[i] = hl;
      rhs[i] =
          3.0 * (hr * (points_[i] - points_[i - 1]) / hl + hl * (points_[i + 1] - points_[i]) / hr);
    }
    for (int i = 1; i < n; ++i) {
      const double w = lower[i] / diag[i - 1];
      diag[i] -= w * upper[i - 1];
      rhs[i] -= w * rhs[i - 1];
    }
    m[n - 1] = rhs[n - 1] / diag[n - 1];
    for (int i = n - 2; i >= 0; --i)
      m[i] = (rhs[i] - upper[i] * m[i + 1]) / diag[i];
  }
  // 4. Power-basis pieces and their arc lengths: double the Gauss-Legendre panels until the
  //    length no longer changes (a smooth piece needs one; a tight bend a few more).
  pieces_.resize(n - 1);
  arc_.assign(n, 0.0);
  for (int i = 0; i + 1 < n; ++i) {
    Piece& p = pieces_[i];
    p.h = knot[i + 1] - knot[i];
    const Vector3d delta = (points_[i + 1] - points_[i]) / p.h;
    p.a = points_[i];
    p.b = m[i];
    p.c = (3.0 * delta - 2.0 * m[i] - m[i + 1]) / p.h;
    p.d = (m[i] + m[i + 1] - 2.0 * delta) / (p.h * p.h);
    p.panels = 1;
    double len = piece_arc(p, p.h);
    for (int k = 0; k < 12; ++k) {
      p.panels *= 2;
      const double finer = piece_arc(p, p.h);
      const bool done = std::abs(finer - len) <= 1e-14 * finer;
      len = finer;
      if (done) break;
    }
    arc_[i + 1] = arc_[i] + len;
  }
  // 5. Rotation-minimising frames on a fine table, from the first tangent and the hint.
  const Vector3d t0 = d1(pieces_[0], 0.0).normalized();
  Vector3d u0 = u_hint - u_hint.dot(t0) * t0;
  if (u0.norm() < 1e-3 * u_hint.norm() || !(u0.norm() > 0)) {
    Eigen::Index axis = 0;
    t0.cwiseAbs().minCoeff(&axis);
    u0 = Vector3d::Unit(axis) - t0[axis] * t0;
  }
  u0.normalize();
  rmf_.push_back(Frame{points_[0], t0, u0, t0.cross(u0)});
  rmf_s_.push_back(0.0);
  for (int i = 0; i + 1 < n; ++i) {
    const Piece& p = pieces_[i];
    for (int j = 1; j <= kFrameSteps; ++j) {
      const double tau = p.h * j / kFrameSteps;
      const Vector3d x =
          j == kFrameSteps ? points_[i + 1] : Vector3d(p.a + tau * (p.b + tau * (p.c + tau * p.d)));
      rmf_.push_back(reflect_step(rmf_.back(), x, d1(p, tau).normalized()));
      rmf_s_.push_back(j == kFrameSteps ? arc_[i + 1] : arc_[i] + piece_arc(p, tau));
    }
  }
}

Centerline Centerline::read_csv(const fs::path& file, const Vector3d& u_hint) {
  std::vector<Vector3d> points;
  int previous_line = 0;
  for (const NumberRow& row :
       read_number_rows(file, "centre line file", 3, "'x, y, z' (three finite numbers, cm)")) {
    const Vector3d p(row.values[0], row.values[1], row.values[2]);
    // Named here by line: the spline would divide by the zero chord.
    UROSIM_CHECK(points.empty() || (p - points.back()).norm() > 1e-12 * (1.0 + p.norm()),
                 file.string(), ":", row.line, ": duplicate of the point on line ", previous_line,
                 " (", p.x(), ", ", p.y(), ", ", p.z(), "); accepted: distinct consecutive points");
    points.push_back(p);
    previous_line = row.line;
  }
  return Centerline(std::move(points), file.string(), u_hint);
}

Vector3d Centerline::d1(const Piece& p, double tau) const {
  return p.b + tau * (2.0 * p.c + 3.0 * tau * p.d);
}

double Centerline::piece_arc(const Piece& p, double tau) const {
  const int panels = std::max(1, static_cast<int>(std::ceil(p.panels * tau / p.h - 1e-12)));
  const double w = tau / panels, half = 0.5 * w;
  double sum = 0;
  for (int k = 0; k < panels; ++k) {
    const double mid = (k + 0.5) * w;
    for (int g = 0; g < 4; ++g)
      sum += kGaussW[g] *
             (d1(p, mid - half * kGaussX[g]).norm() + d1(p, mid + half * kGaussX[g]).norm());
  }
  return half * sum;
}

Centerline::Locus Centerline::locate(double s) const {
  s = std::clamp(s, 0.0, length());
  const int last = static_cast<int>(pieces_.size()) - 1;
  const int i = std::clamp(
      static_cast<int>(std::upper_bound(arc_.begin(), arc_.end(), s) - arc_.begin()) - 1, 0, last);
  const Piece& p = pieces_[i];
  const double target = s - arc_[i], piece_len = arc_[i + 1] - arc_[i];
  if (target <= 0) return {i, 0.0};
  if (target >= piece_len) return {i, p.h};
  // Newton on the arc length, bracketed: the speed is positive away from cusps, where bisection
  // takes over.
  double lo = 0, hi = p.h, tau = p.h * target / piece_len;
  for (int it = 0; it < 100; ++it) {
    const double f = piece_arc(p, tau) - target;
    if (std::abs(f) <= 1e-15 * (1.0 + length())) break;
    (f > 0 ? hi : lo) = tau;
    const double speed = d1(p, tau).norm();
    double next = speed > 0 ? tau - f / speed : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == tau) break;
    tau = next;
  }
  return {i, tau};
}

Vector3d Centerline::position(double s) const {
  const auto [i, tau] = locate(s);
  const Piece& p = pieces_[i];
  return p.a + tau * (p.b + tau * (p.c + tau * p.d));
}

Vector3d Centerline::tangent(double s) const {
  const auto [i, tau] = locate(s);
  return d1(pieces_[i], tau).normalized();
}

double Centerline::curvature_at(const Piece& p, double tau) const {
  const Vector3d x1 = d1(p, tau), x2 = 2.0 * p.c + 6.0 * tau * p.d;
  const double speed = x1.norm();
  return x1.cross(x2).norm() / (speed * speed * speed);
}

double Centerline::curvature(double s) const {
  const auto [i, tau] = locate(s);
  return curvature_at(pieces_[i], tau);
}

Frame Centerline::frame(double s) const {
  s = std::clamp(s, 0.0, length());
  const int j = std::clamp(
      static_cast<int>(std::upper_bound(rmf_s_.begin(), rmf_s_.end(), s) - rmf_s_.begin()) - 1, 0,
      static_cast<int>(rmf_.size()) - 1);
  const auto [i, tau] = locate(s);
  const Piece& p = pieces_[i];
  const Vector3d x = p.a + tau * (p.b + tau * (p.c + tau * p.d)), t = d1(p, tau).normalized();
  if (s - rmf_s_[j] <= 1e-13 * length()) {  // on a table entry: no chord to reflect in
    Vector3d u = rmf_[j].u - rmf_[j].u.dot(t) * t;
    u.normalize();
    return Frame{x, t, u, t.cross(u)};
  }
  return reflect_step(rmf_[j], x, t);
}

Bend Centerline::tightest_bend() const {
  int best_piece = 0;
  double best_tau = 0, best_k = -1;
  for (std::size_t i = 0; i < pieces_.size(); ++i)
    for (int j = 0; j <= kBendSamples; ++j) {
      const double tau = pieces_[i].h * j / kBendSamples, k = curvature_at(pieces_[i], tau);
      if (k > best_k) best_k = k, best_piece = static_cast<int>(i), best_tau = tau;
    }
  // Golden-section search for the maximum between the neighbouring samples.
  const Piece& p = pieces_[best_piece];
  const double step = p.h / kBendSamples;
  double a = std::max(0.0, best_tau - step), b = std::min(p.h, best_tau + step);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a);
  double kc = curvature_at(p, c), kd = curvature_at(p, d);
  for (int it = 0; it < 60; ++it) {
    if (kc > kd) {
      b = d, d = c, kd = kc;
      c = b - g * (b - a), kc = curvature_at(p, c);
    } else {
      a = c, c = d, kc = kd;
      d = a + g * (b - a), kd = curvature_at(p, d);
    }
  }
  const double tau = std::max(kc, kd) > best_k ? 0.5 * (a + b) : best_tau;
  const double k = std::max(best_k, curvature_at(p, tau));
  return Bend{arc_[best_piece] + piece_arc(p, tau),
              k > 0 ? 1.0 / k : std::numeric_limits<double>::infinity()};
}

void Centerline::check_bends(double outer_radius, double margin) const {
  const Bend b = tightest_bend();
  const double limit = margin * outer_radius;
  UROSIM_CHECK(b.radius > limit, source_, ": bend of radius ", b.radius, " cm at arc length ",
               b.arc_length, " cm is tighter than ", margin == 1.0 ? "" : cat(margin, " x "),
               "the wall's outer radius ", outer_radius, " cm; accepted: radius of curvature > ",
               limit, " cm");
}

Centerline Centerline::straight(double length) {
  UROSIM_CHECK(length > 0 && std::isfinite(length), "straight centre line: length ", length,
               " cm; accepted: > 0 cm");
  std::vector<Eigen::Vector3d> p;
  for (int k = 0; k <= 4; ++k)
    p.emplace_back(0.0, 0.0, length * k / 4.0);
  return Centerline(std::move(p), cat("straight centre line (", length, " cm)"));
}

}  // namespace urosim::geometry
