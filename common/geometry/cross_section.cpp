// Cross-sections: analytic star and circle lumens, checked CSV polygons, sampling for wall meshes.
#include "common/geometry/cross_section.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>

#include "common/error.hpp"
#include "common/geometry/number_rows.hpp"
#include "common/scene.hpp"

namespace urosim::geometry {

namespace {

namespace fs = std::filesystem;
using Eigen::Vector2d;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// 8-point Gauss-Legendre on [-1, 1]: exact to degree 15, so the star's smooth arc-length integrand
// converges to round-off on a few dozen panels per tip.
constexpr std::array<double, 4> kGaussX = {0.1834346424956498, 0.5255324099163290,
                                           0.7966664774136267, 0.9602898564975363};
constexpr std::array<double, 4> kGaussW = {0.3626837833783620, 0.3137066458778873,
                                           0.2223810344533745, 0.1012285362903763};
constexpr int kPanelsPerTip = 64;
// Analytic contours become polygons of this many points only to test containment against a CSV
// contour; the chord error is 1e-6 of the radius.
constexpr int kCheckPoints = 4096;

double cross2(const Vector2d& a, const Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

std::string uv(const Vector2d& p) {
  return cat("(", p.x(), ", ", p.y(), ")");
}

// Whether segments [a, b] and [c, d] cross or touch (collinear overlap included).
bool segments_meet(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d) {
  const double d1 = cross2(b - a, c - a), d2 = cross2(b - a, d - a);
  const double d3 = cross2(d - c, a - c), d4 = cross2(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  auto on = [](const Vector2d& p, const Vector2d& q, const Vector2d& r, double o) {
    return o == 0 && r.x() >= std::min(p.x(), q.x()) && r.x() <= std::max(p.x(), q.x()) &&
           r.y() >= std::min(p.y(), q.y()) && r.y() <= std::max(p.y(), q.y());
  };
  return on(a, b, c, d1) || on(a, b, d, d2) || on(c, d, a, d3) || on(c, d, b, d4);
}

// Crossing-number test; `p` on the boundary counts either way.

// The nearest crossing of the ray from the centre along `dir` with the polygon: edge index and
// fraction along it; edge -1 when there is none.
std::pair<int, double> ray_crossing(const std::vector<Vector2d>& v, const Vector2d& dir) {
  int best = -1;
  double best_t = INFINITY, best_lambda = 0;
  const int n = static_cast<int>(v.size());
  for (int i = 0; i < n; ++i) {
    const Vector2d& a = v[i];
    const Vector2d e = v[(i + 1) % n] - a;
    const double den = cross2(e, dir);
    if (den == 0) continue;
    const double lambda = cross2(dir, a) / den;
    const double t = cross2(a, e) / cross2(dir, e);
    // A small tolerance so a ray through a vertex is not lost between its two edges.
    if (lambda < -1e-12 || lambda > 1 + 1e-12 || t <= 0 || t >= best_t) continue;
    best = i;
    best_t = t;
    best_lambda = std::clamp(lambda, 0.0, 1.0);
  }
  return {best, best_lambda};
}

std::vector<std::pair<int, Vector2d>> read_uv_csv(const fs::path& file) {
  std::vector<std::pair<int, Vector2d>> rows;
  for (const NumberRow& row :
       read_number_rows(file, "contour file", 2, "'u, v' (two finite numbers, cm)"))
    rows.emplace_back(row.line, Vector2d(row.values[0], row.values[1]));
  return rows;
}

}  // namespace

// ---- Contour ------------------------------------------------------------------------------------

Contour Contour::circle(double radius) {
  UROSIM_CHECK(std::isfinite(radius) && radius > 0, "circle: radius must be > 0 cm (got ", radius,
               ")");
  Contour c;
  c.r0_ = radius;
  c.perimeter_ = kTwoPi * radius;
  c.source_ = "circle";
  return c;
}

Contour Contour::star(int points, double mean_radius, double depth) {
  UROSIM_CHECK(points >= 2, "star: need at least 2 tips (got ", points, ")");
  UROSIM_CHECK(std::isfinite(mean_radius) && mean_radius > 0,
               "star: mean radius must be > 0 cm (got ", mean_radius, ")");
  // depth < 1 keeps r(theta) > 0, which makes the curve simple and star-shaped.
  UROSIM_CHECK(depth >= 0 && depth < 1, "star: depth ", depth, " is outside [0, 1)");
  if (depth == 0) return circle(mean_radius);
  Contour c;
  c.lobes_ = points;
  c.r0_ = mean_radius;
  c.depth_ = depth;
  c.source_ = "star";
  const int panels = kPanelsPerTip * points;
  const double h = kTwoPi / panels;
  c.panel_arc_.assign(panels + 1, 0.0);
  for (int i = 0; i < panels; ++i) {
    const double mid = (i + 0.5) * h, half = 0.5 * h;
    double sum = 0;
    for (int g = 0; g < 4; ++g)
      sum += kGaussW[g] * (c.speed(mid - half * kGaussX[g]) + c.speed(mid + half * kGaussX[g]));
    c.panel_arc_[i + 1] = c.panel_arc_[i] + half * sum;
  }
  c.perimeter_ = c.panel_arc_.back();
  return c;
}

double Contour::star_mean_radius(double area, double depth) {
  // Area = (1/2) int r^2 dtheta = pi r0^2 (1 + d^2 / 2): the cross term integrates to zero.
  return std::sqrt(area / (std::numbers::pi * (1.0 + 0.5 * depth * depth)));
}

Contour Contour::polygon(std::vector<Vector2d> v, const std::string& source) {
  for (std::size_t i = 0; i < v.size(); ++i)
    UROSIM_CHECK(v[i].allFinite(), source, ": point ", i + 1, " is not finite");
  UROSIM_CHECK(v.size() >= 3, source, ": a contour needs at least 3 points (got ", v.size(), ")");
  double size = 0;
  for (const auto& p : v)
    size = std::max(size, (p - v[0]).norm());
  const double same = 1e-9 * std::max(size, 1e-300);
  if ((v.back() - v.front()).norm() <= same) v.pop_back();  // explicitly closed
  const int n = static_cast<int>(v.size());
  UROSIM_CHECK(n >= 3, source, ": a contour needs at least 3 distinct points (got ", n, ")");
  double longest = 0;
  for (int i = 0; i + 1 < n; ++i) {
    const double len = (v[i + 1] - v[i]).norm();
    UROSIM_CHECK(len > same, source, ": points ", i + 1, " and ", i + 2, " are the same point ",
                 uv(v[i]), "; accepted: distinct consecutive points");
    longest = std::max(longest, len);
  }
  // An implicit closing edge much longer than every other edge means the digitising stopped short.
  const double gap = (v.front() - v.back()).norm();
  UROSIM_CHECK(
      gap <= 3.0 * longest, source, ": the contour is not closed: the gap from the last ", "point ",
      uv(v.back()), " back to the first ", uv(v.front()), " is ", gap,
      " cm, more than 3 times its longest edge (", longest,
      " cm); accepted: a closed contour (go all the way round, or repeat the first point)");
  for (int i = 0; i < n; ++i) {
    const Vector2d e1 = v[i] - v[(i + n - 1) % n], e2 = v[(i + 1) % n] - v[i];
    UROSIM_CHECK(std::abs(cross2(e1, e2)) > 1e-12 * e1.norm() * e2.norm() || e1.dot(e2) > 0, source,
                 ": the contour folds back on itself at point ", i + 1, " ", uv(v[i]),
                 "; accepted: a simple contour");
  }
  for (int i = 0; i < n; ++i)
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      UROSIM_CHECK(!segments_meet(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n]), source,
                   ": the contour crosses itself: the edge from point ", i + 1, " ", uv(v[i]),
                   " meets the edge from point ", j + 1, " ", uv(v[j]),
                   "; accepted: a simple contour (no self-intersection)");
    }
  if (polygon_area(v) < 0) std::reverse(v.begin(), v.end());  // clockwise: reorder
  UROSIM_CHECK(inside_polygon(v, Vector2d::Zero()), source,
               ": the section centre (0, 0) is not inside the contour; accepted: u, v in cm ",
               "relative to the centre line, which runs inside the lumen");
  Contour c;
  c.vertices_ = std::move(v);
  c.source_ = source;
  c.cumulative_.assign(n + 1, 0.0);
  for (int i = 0; i < n; ++i)
    c.cumulative_[i + 1] = c.cumulative_[i] + (c.vertices_[(i + 1) % n] - c.vertices_[i]).norm();
  c.perimeter_ = c.cumulative_.back();
  const auto [edge, lambda] = ray_crossing(c.vertices_, Vector2d::UnitX());
  UROSIM_ASSERT(edge >= 0);  // the centre is inside, so the ray leaves somewhere
  c.arc_origin_ = c.cumulative_[edge] + lambda * (c.cumulative_[edge + 1] - c.cumulative_[edge]);
  return c;
}

Contour Contour::read_csv(const fs::path& file) {
  std::vector<Vector2d> v;
  for (const auto& [line, p] : read_uv_csv(file))
    v.push_back(p);
  return polygon(std::move(v), file.string());
}

std::string Contour::describe() const {
  if (!analytic()) return cat("contour from ", source_, " (", vertices_.size(), " points)");
  if (lobes_ == 0) return cat("circle of radius ", r0_, " cm");
  return cat(lobes_, "-point star (mean radius ", r0_, " cm, depth ", depth_, ")");
}

double Contour::speed(double theta) const {
  const double r = r0_ * (1.0 + depth_ * std::cos(lobes_ * theta));
  const double dr = -r0_ * depth_ * lobes_ * std::sin(lobes_ * theta);
  return std::hypot(r, dr);
}

double Contour::arc_to(double theta) const {
  if (lobes_ == 0) return r0_ * theta;
  const int panels = static_cast<int>(panel_arc_.size()) - 1;
  const double h = kTwoPi / panels;
  const int i = std::clamp(static_cast<int>(theta / h), 0, panels - 1);
  const double a = i * h, half = 0.5 * (theta - a), mid = a + half;
  double sum = 0;
  for (int g = 0; g < 4; ++g)
    sum += kGaussW[g] * (speed(mid - half * kGaussX[g]) + speed(mid + half * kGaussX[g]));
  return panel_arc_[i] + half * sum;
}

double Contour::theta_at(double s) const {
  if (lobes_ == 0) return s / r0_;
  const int panels = static_cast<int>(panel_arc_.size()) - 1;
  const double h = kTwoPi / panels;
  const int i =
      std::clamp(static_cast<int>(std::upper_bound(panel_arc_.begin(), panel_arc_.end(), s) -
                                  panel_arc_.begin()) -
                     1,
                 0, panels - 1);
  // Newton on arc_to(theta) = s, kept inside the panel; the speed is bounded away from zero.
  double lo = i * h, hi = lo + h;
  double theta = lo + (s - panel_arc_[i]) / speed(lo + 0.5 * h);
  for (int it = 0; it < 50; ++it) {
    theta = std::clamp(theta, lo, hi);
    const double f = arc_to(theta) - s;
    if (std::abs(f) <= 1e-15 * perimeter_) break;
    (f > 0 ? hi : lo) = theta;
    theta -= f / speed(theta);
    if (theta <= lo || theta >= hi) theta = 0.5 * (lo + hi);
  }
  return theta;
}

double Contour::area() const {
  if (analytic()) return std::numbers::pi * r0_ * r0_ * (1.0 + 0.5 * depth_ * depth_);
  return polygon_area(vertices_);
}

double Contour::perimeter() const {
  return perimeter_;
}

Vector2d Contour::centroid() const {
  if (analytic()) return Vector2d::Zero();  // n-fold symmetric about the centre
  Vector2d c = Vector2d::Zero();
  const int n = static_cast<int>(vertices_.size());
  for (int i = 0; i < n; ++i) {
    const Vector2d &a = vertices_[i], &b = vertices_[(i + 1) % n];
    c += cross2(a, b) * (a + b);
  }
  return c / (6.0 * area());
}

double Contour::max_radius() const {
  if (analytic()) return r0_ * (1.0 + depth_);
  double r = 0;
  for (const auto& p : vertices_)
    r = std::max(r, p.norm());
  return r;
}

bool Contour::star_shaped() const {
  if (analytic()) return true;
  // Simple, counter-clockwise and around the centre: star-shaped iff the polar angle grows along
  // every edge.
  const int n = static_cast<int>(vertices_.size());
  for (int i = 0; i < n; ++i)
    if (cross2(vertices_[i], vertices_[(i + 1) % n]) <= 0) return false;
  return true;
}

bool Contour::contains(const Vector2d& p) const {
  if (analytic()) return p.norm() < radius(std::atan2(p.y(), p.x()));
  return inside_polygon(vertices_, p);
}

double Contour::radius(double theta) const {
  if (analytic()) return r0_ * (1.0 + depth_ * std::cos(lobes_ * theta));
  return at_angle(theta).norm();
}

Vector2d Contour::at_angle(double theta) const {
  const Vector2d dir(std::cos(theta), std::sin(theta));
  if (analytic()) return radius(theta) * dir;
  const auto [edge, lambda] = ray_crossing(vertices_, dir);
  UROSIM_ASSERT(edge >= 0);
  const int n = static_cast<int>(vertices_.size());
  const Vector2d p = vertices_[edge] + lambda * (vertices_[(edge + 1) % n] - vertices_[edge]);
  return p.norm() * dir;  // exactly on the ray
}

Vector2d Contour::at_arc_length(double s) const {
  double t = std::fmod(s, perimeter_);
  if (t < 0) t += perimeter_;
  if (analytic()) return at_angle(theta_at(t));
  t = std::fmod(t + arc_origin_, perimeter_);
  const int n = static_cast<int>(vertices_.size());
  const int i =
      std::clamp(static_cast<int>(std::upper_bound(cumulative_.begin(), cumulative_.end(), t) -
                                  cumulative_.begin()) -
                     1,
                 0, n - 1);
  const double len = cumulative_[i + 1] - cumulative_[i];
  return vertices_[i] + (t - cumulative_[i]) / len * (vertices_[(i + 1) % n] - vertices_[i]);
}

std::vector<Vector2d> Contour::polyline(int n) const {
  if (!analytic()) return vertices_;
  std::vector<Vector2d> p(n);
  for (int k = 0; k < n; ++k)
    p[k] = at_angle(kTwoPi * k / n);
  return p;
}

// ---- CrossSection -------------------------------------------------------------------------------

CrossSection::CrossSection(Contour inner, Contour outer, Sampling sampling)
    : inner_(std::move(inner)), outer_(std::move(outer)), sampling_(sampling) {
  const std::string pair = cat(inner_.source(), " inside ", outer_.source());
  if (inner_.analytic() && outer_.analytic()) {
    // Both are r(theta) about the centre: compare radii on a grid finer than any tip.
    for (int k = 0; k < kCheckPoints; ++k) {
      const double theta = kTwoPi * k / kCheckPoints;
      const double ri = inner_.radius(theta), ro = outer_.radius(theta);
      UROSIM_CHECK(ri < ro, pair, ": the lumen reaches ", ri, " cm from the centre at ",
                   theta * 180 / std::numbers::pi, " deg, where the outer contour is at ", ro,
                   " cm; accepted: the lumen strictly inside the outer contour (a smaller ",
                   "lumen or depth, or a larger outer radius)");
    }
  } else {
    const auto p = inner_.polyline(kCheckPoints), q = outer_.polyline(kCheckPoints);
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = 0; j < q.size(); ++j)
        UROSIM_CHECK(!segments_meet(p[i], p[(i + 1) % p.size()], q[j], q[(j + 1) % q.size()]), pair,
                     ": the lumen contour crosses or touches the outer contour near ", uv(p[i]),
                     " cm; accepted: the inner contour strictly inside the outer one");
    UROSIM_CHECK(outer_.contains(p[0]), pair, ": the lumen contour lies outside the outer ",
                 "contour; accepted: the inner contour strictly inside the outer one");
  }
  if (sampling_ != Sampling::arc_length) points(3, sampling_);  // refuses non-star-shaped now
}

CrossSection CrossSection::star(int points, double lumen_area, double depth, double outer_radius) {
  return CrossSection(Contour::star(points, Contour::star_mean_radius(lumen_area, depth), depth),
                      Contour::circle(outer_radius));
}

CrossSection CrossSection::circle(double lumen_radius, double outer_radius) {
  return CrossSection(Contour::circle(lumen_radius), Contour::circle(outer_radius));
}

std::string CrossSection::describe() const {
  static const char* const names[] = {"equal_angle", "lumen_arc_length", "arc_length"};
  return cat("lumen: ", inner_.describe(), ", area ", inner_.area(),
             " cm2; outer: ", outer_.describe(), "; wall area ", wall_area(), " cm2; sampling ",
             names[static_cast<int>(sampling_)]);
}

SectionPoints CrossSection::points(int n, Sampling sampling) const {
  UROSIM_CHECK(n >= 3, "cross-section: need at least 3 points per contour (got ", n, ")");
  if (sampling != Sampling::arc_length)
    for (const Contour* c : {&inner_, &outer_})
      UROSIM_CHECK(
          c->star_shaped(), c->source(), ": some ray from the section centre crosses ",
          "this contour more than once, so its points cannot share rays with the other ",
          "contour; accepted: sampling: arc_length, or a contour star-shaped about (0, 0)");
  SectionPoints s;
  s.inner.resize(n);
  s.outer.resize(n);
  for (int k = 0; k < n; ++k) {
    switch (sampling) {
      case Sampling::equal_angle: {
        const double theta = kTwoPi * k / n;
        s.inner[k] = inner_.at_angle(theta);
        s.outer[k] = outer_.at_angle(theta);
        break;
      }
      case Sampling::lumen_arc_length: {
        s.inner[k] = inner_.at_arc_length(inner_.perimeter() * k / n);
        s.outer[k] = outer_.at_angle(std::atan2(s.inner[k].y(), s.inner[k].x()));
        break;
      }
      case Sampling::arc_length:
        s.inner[k] = inner_.at_arc_length(inner_.perimeter() * k / n);
        s.outer[k] = outer_.at_arc_length(outer_.perimeter() * k / n);
        break;
    }
  }
  return s;
}

CrossSection CrossSection::from_scene(const Node& node, const fs::path& base_dir) {
  const std::string shape = node.choice("shape", {"star", "circle", "csv"}, "star");
  const std::string sampling_name =
      node.choice("sampling", {"equal_angle", "lumen_arc_length", "arc_length"}, "equal_angle");
  const Sampling sampling = sampling_name == "equal_angle"        ? Sampling::equal_angle
                            : sampling_name == "lumen_arc_length" ? Sampling::lumen_arc_length
                                                                  : Sampling::arc_length;
  auto refuse = [&](const char* key, const char* why) {
    UROSIM_CHECK(!node.has(key), node.path_of(key), ": not used with shape: ", shape, " (", why,
                 ")");
  };
  auto file = [&](const std::string& key) {
    const fs::path p(node.text(key));
    return p.is_absolute() || base_dir.empty() ? p : base_dir / p;
  };
  double outer_radius = 0.25;  // Eq 5.41's r (errata.md, chapter 4)
  if (!node.has("outer_csv")) {
    outer_radius = node.quantity("outer_radius", Dim::length, outer_radius);
    UROSIM_CHECK(outer_radius > 0, node.path_of("outer_radius"), ": ", outer_radius,
                 " cm; accepted: > 0");
  }
  if (shape == "csv") {
    refuse("points", "the star's tips");
    refuse("depth", "the star's depth");
    refuse("lumen_area", "the lumen is the inner_csv contour");
    refuse("lumen_radius", "the lumen is the inner_csv contour");
    UROSIM_CHECK(node.has("inner_csv"), node.path_of("inner_csv"),
                 ": required with shape: csv (the lumen contour, 'u, v' per line in cm)");
    UROSIM_CHECK(!(node.has("outer_csv") && node.has("outer_radius")), node.path(),
                 ": give outer_csv or outer_radius, not both");
    const fs::path inner_file = file("inner_csv");
    const std::optional<fs::path> outer_file =
        node.has("outer_csv") ? std::optional(file("outer_csv")) : std::nullopt;
    node.done();
    try {
      return CrossSection(
          Contour::read_csv(inner_file),
          outer_file ? Contour::read_csv(*outer_file) : Contour::circle(outer_radius), sampling);
    } catch (const InputError& e) {
      throw InputError(cat(node.path(), ": ", e.what()));
    }
  }
  refuse("inner_csv", "only for shape: csv");
  refuse("outer_csv", "only for shape: csv");
  UROSIM_CHECK(!(node.has("lumen_area") && node.has("lumen_radius")), node.path(),
               ": give lumen_area or lumen_radius, not both");
  int points = 0;
  double depth = 0;
  if (shape == "star") {
    points = static_cast<int>(node.integer("points", 5));
    UROSIM_CHECK(points >= 3 && points <= 6, node.path_of("points"), ": ", points,
                 "; accepted: 3 to 6 (the star's tips, thesis 1.5.2)");
    // No value in the thesis: 0.4 gives a clearly five-pointed lumen that still opens wide.
    depth = node.quantity("depth", Dim::none, 0.4);
    UROSIM_CHECK(depth >= 0 && depth < 1, node.path_of("depth"), ": ", depth,
                 "; accepted: 0 <= depth < 1 (relative amplitude of the star's radius)");
  } else {
    refuse("points", "only for shape: star");
    refuse("depth", "only for shape: star");
  }
  double r0 = 0;
  if (node.has("lumen_radius")) {
    r0 = node.quantity("lumen_radius", Dim::length);
    UROSIM_CHECK(r0 > 0, node.path_of("lumen_radius"), ": ", r0, " cm; accepted: > 0");
  } else {
    // Woodburne's open lumen at full diuresis, 2 mm^2 (thesis 1.5.2, clinical.csv).
    const double area = node.quantity("lumen_area", Dim::area, 0.02);
    UROSIM_CHECK(area > 0, node.path_of("lumen_area"), ": ", area, " cm2; accepted: > 0");
    r0 = Contour::star_mean_radius(area, depth);
  }
  node.done();
  try {
    return CrossSection(shape == "star" ? Contour::star(points, r0, depth) : Contour::circle(r0),
                        Contour::circle(outer_radius), sampling);
  } catch (const InputError& e) {
    throw InputError(cat(node.path(), ": ", e.what()));
  }
}

double polygon_area(const std::vector<Vector2d>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    a += cross2(p[i], p[(i + 1) % p.size()]);
  return 0.5 * a;
}

double polygon_perimeter(const std::vector<Vector2d>& p) {
  double l = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    l += (p[(i + 1) % p.size()] - p[i]).norm();
  return l;
}

bool inside_polygon(const std::vector<Vector2d>& v, const Vector2d& p) {
  bool in = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y() > p.y()) != (v[j].y() > p.y()) &&
        p.x() < v[j].x() + (p.y() - v[j].y()) * (v[i].x() - v[j].x()) / (v[i].y() - v[j].y()))
      in = !in;
  }
  return in;
}

}  // namespace urosim::geometry
