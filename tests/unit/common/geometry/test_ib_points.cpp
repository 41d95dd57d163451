// Immersed-boundary points on a lumen surface (issue 3, acceptance 5): areas that sum to the
// surface's, sub-triangle edges within [h/2, h] or reported, a conforming subdivision, and a
// force transfer that keeps the total force and the moment.
//
// The surface area the points must sum to: for a surface whose quads are planar (a polygonal
// prism along a straight line, a polygon swept around an axis, whose quads are trapezoids) the
// surface is the union of those flat quads and its area is exact and known independently of the
// subdivision (perimeter x length; the trapezoid formula). A bilinear patch that is not planar has
// a curved area that no flat subdivision reproduces, so it is used for the transfer tests only.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/geometry/ib_points.hpp"

namespace urosim::geometry {
namespace {

using Vec3 = Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

Vec3 at(std::span<const double> x, long n) {
  return {x[3 * n], x[3 * n + 1], x[3 * n + 2]};
}

// A stellate cross-section (thesis 1.5.2): `points` nodes at uneven angles (spacing varying by a
// factor (1 + uneven) / (1 - uneven) around), radius R (1 + depth cos 5 theta).
std::vector<std::array<double, 2>> star(int points, double radius, double depth, double uneven) {
  std::vector<std::array<double, 2>> s;
  for (int j = 0; j < points; ++j) {
    const double t = 2 * kPi * j / points;
    const double th =
        t + uneven / 2 * std::sin(2 * t);  // d theta / d t in [1 - uneven, 1 + uneven]
    const double r = radius * (1 + depth * std::cos(5 * th));
    s.push_back({r * std::cos(th), r * std::sin(th)});
  }
  return s;
}

// Ring positions with spacings between 0.1 and 0.7 cm, in no order (the swept lumen's range).
std::vector<double> stations(int rings, double first = 0.1, double last = 0.7) {
  std::vector<double> s = {0.0};
  for (int r = 1; r < rings; ++r)
    s.push_back(s.back() + first + (last - first) * std::fmod(0.618034 * r, 1.0));
  return s;
}

struct Grid {
  int rings = 0, points = 0;
  std::vector<double> x;
  double exact_area = 0;  // of the flat quads, where they are planar; 0 otherwise
};

// The section along a straight line: every quad is a rectangle.
Grid prism(const std::vector<std::array<double, 2>>& section, const std::vector<double>& z) {
  Grid g{static_cast<int>(z.size()), static_cast<int>(section.size()), {}, 0};
  for (const double zr : z)
    for (const auto& p : section)
      g.x.insert(g.x.end(), {p[0], p[1], zr});
  double perimeter = 0;
  for (std::size_t j = 0; j < section.size(); ++j) {
    const auto& a = section[j];
    const auto& b = section[(j + 1) % section.size()];
    perimeter += std::hypot(b[0] - a[0], b[1] - a[1]);
  }
  g.exact_area = perimeter * (z.back() - z.front());
  return g;
}

// The section (u, v) in the meridian plane at distance R0 + u from the z axis, swept around it to
// the angles phi (a curved tube like the ureter's bends). Ring r is the section turned by phi_r,
// so the edges of a quad across rings are parallel chords: each quad is a planar trapezoid of
// parallel sides c = 2 rho sin(dphi / 2) and height sqrt((d rho cos(dphi / 2))^2 + dz^2).
// twist != 0 also turns the section by twist * r within its plane and scales it, which makes the
// quads non-planar (no exact area).
Grid sweep(const std::vector<std::array<double, 2>>& section, double R0,
           const std::vector<double>& phi, double twist = 0) {
  Grid g{static_cast<int>(phi.size()), static_cast<int>(section.size()), {}, 0};
  for (std::size_t r = 0; r < phi.size(); ++r) {
    const double c = std::cos(twist * r), s = std::sin(twist * r);
    const double scale = 1 + (twist != 0 ? 0.15 * std::sin(1.3 * r) : 0.0);
    for (const auto& p : section) {
      const double u = scale * (c * p[0] - s * p[1]), v = scale * (s * p[0] + c * p[1]);
      const double rho = R0 + u;
      g.x.insert(g.x.end(), {rho * std::cos(phi[r]), rho * std::sin(phi[r]), v});
    }
  }
  if (twist == 0)
    for (std::size_t r = 0; r + 1 < phi.size(); ++r) {
      const double half = 0.5 * (phi[r + 1] - phi[r]);
      for (std::size_t j = 0; j < section.size(); ++j) {
        const auto& a = section[j];
        const auto& b = section[(j + 1) % section.size()];
        const double ca = 2 * (R0 + a[0]) * std::sin(half), cb = 2 * (R0 + b[0]) * std::sin(half);
        g.exact_area += 0.5 * (ca + cb) * std::hypot((b[0] - a[0]) * std::cos(half), b[1] - a[1]);
      }
    }
  return g;
}

// Angles whose arc lengths at R0 are the stations' spacings.
std::vector<double> angles(int rings, double R0) {
  std::vector<double> phi;
  for (const double s : stations(rings))
    phi.push_back(s / R0);
  return phi;
}

// The thesis-like lumen: 30 nodes around a 5-point star of radius 0.1 cm (spacing 0.01-0.04 cm),
// rings 0.1-0.7 cm apart, h = 0.036 cm (Domain 4's cell).
constexpr double kH = 0.036;
Grid lumen_prism() {
  return prism(star(30, 0.1, 0.25, 0.6), stations(12));
}
Grid lumen_torus() {
  return sweep(star(30, 0.1, 0.25, 0.6), 2.0, angles(12, 2.0));
}
Grid lumen_twisted() {
  return sweep(star(30, 0.1, 0.25, 0.6), 2.0, angles(12, 2.0), 0.25);
}

std::vector<double> random_values(long n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> v(n);
  for (auto& e : v)
    e = u(rng);
  return v;
}

// Total force and moment about c of forces f at positions x (3 per entry), and the scale
// sum |x - c| |f| that the moment's error is measured against.
struct Resultant {
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  double force_scale = 0, moment_scale = 0;
};
Resultant resultant(std::span<const double> x, std::span<const double> f, const Vec3& c) {
  Resultant out;
  for (std::size_t i = 0; i < f.size() / 3; ++i) {
    const Vec3 fi = at(f, i), ri = at(x, i) - c;
    out.force += fi;
    out.moment += ri.cross(fi);
    out.force_scale += fi.norm();
    out.moment_scale += ri.norm() * fi.norm();
  }
  return out;
}

TEST(IbPoints, AreasSumToTheSurfaceAreaOfPlanarQuads) {
  for (const auto& [name, g] :
       {std::pair{"prism", lumen_prism()}, {"torus sweep", lumen_torus()}}) {
    const IbPointSet p = subdivide_quad_grid(g.x, g.rings, g.points, kH);
    const double err = std::abs(p.stats.total_area - g.exact_area) / g.exact_area;
    std::printf("[ measured ] %s: %s; area error %.2e relative\n", name, describe(p.stats).c_str(),
                err);
    EXPECT_LT(err, 1e-10) << name;
    double plain = 0;
    for (const double a : p.area)
      plain += a;
    EXPECT_NEAR(plain / g.exact_area, 1.0, 1e-10) << name;
  }
}

// The stats are recounted from the sub-triangles themselves: centroid, area, and every edge.
void expect_stats_match_triangles(const IbPointSet& p, double h, const std::string& name) {
  ASSERT_EQ(p.triangles.size(), 9u * p.size());
  long below = 0, above = 0;
  double lo = 1e300, hi = 0;
  for (long i = 0; i < p.size(); ++i) {
    const Vec3 a = at(p.triangles, 3 * i), b = at(p.triangles, 3 * i + 1),
               c = at(p.triangles, 3 * i + 2);
    EXPECT_LT((at(p.x, i) - (a + b + c) / 3).norm(), 1e-14) << name << " point " << i;
    EXPECT_NEAR(p.area[i], 0.5 * (b - a).cross(c - a).norm(), 1e-16) << name << " point " << i;
    bool l = false, u = false;
    for (const double e : {(b - a).norm(), (c - b).norm(), (a - c).norm()}) {
      lo = std::min(lo, e);
      hi = std::max(hi, e);
      l = l || e < 0.5 * h * (1 - 1e-12);
      u = u || e > h * (1 + 1e-12);
    }
    below += l;
    above += u;
  }
  EXPECT_EQ(p.stats.below_half_h, below) << name;
  EXPECT_EQ(p.stats.above_h, above) << name;
  EXPECT_DOUBLE_EQ(p.stats.min_edge, lo) << name;
  EXPECT_DOUBLE_EQ(p.stats.max_edge, hi) << name;
}

TEST(IbPoints, EveryEdgeIsWithinTheBoundsOrReported) {
  IbOptions keep;
  keep.keep_triangles = true;
  for (const auto& [name, g] : {std::pair{"prism", lumen_prism()},
                                {"torus sweep", lumen_torus()},
                                {"twisted sweep", lumen_twisted()}}) {
    const IbPointSet p = subdivide_quad_grid(g.x, g.rings, g.points, kH, keep);
    expect_stats_match_triangles(p, kH, name);
    // The upper bound holds always, diagonals included.
    EXPECT_EQ(p.stats.above_h, 0) << name;
    EXPECT_LE(p.stats.max_edge, kH * (1 + 1e-12)) << name;
    // This lumen's nodes are closer around than h / 2, as in the thesis's meshes: the lower bound
    // cannot hold there and is reported with the edges that cause it.
    EXPECT_GT(p.stats.short_parent_edges, 0) << name;
    EXPECT_GT(p.stats.below_half_h, 0) << name;
    std::printf("[ measured ] %s: edges %.4f..%.4f cm = %.3f..%.3f h; %ld of %ld below h/2\n", name,
                p.stats.min_edge, p.stats.max_edge, p.stats.min_edge / kH, p.stats.max_edge / kH,
                p.stats.below_half_h, p.stats.points);
  }
}

TEST(IbPoints, ResolvableSurfaceMeetsBothBounds) {
  // Node spacing 0.06-0.11 cm around and 0.1-0.3 cm along: every edge can be cut into [h/2, h].
  const Grid g = prism(star(16, 0.2, 0.1, 0.3), stations(8, 0.1, 0.3));
  IbOptions keep;
  keep.keep_triangles = true;
  const IbPointSet p = subdivide_quad_grid(g.x, g.rings, g.points, kH, keep);
  expect_stats_match_triangles(p, kH, "resolvable prism");
  std::printf("[ measured ] resolvable prism: %s\n", describe(p.stats).c_str());
  EXPECT_EQ(p.stats.short_parent_edges, 0);
  EXPECT_EQ(p.stats.below_half_h, 0);
  EXPECT_EQ(p.stats.above_h, 0);
  EXPECT_GE(p.stats.min_edge, 0.5 * kH);
  EXPECT_LE(p.stats.max_edge, kH * (1 + 1e-12));
  EXPECT_NEAR(p.stats.total_area / g.exact_area, 1.0, 1e-10);
}

// A regular polygon prism with square-ish cells of side L: the diagonal decides the counts.
Grid square_cells(double side_along, double side_around) {
  const int n = 24;
  const double radius = side_around / (2 * std::sin(kPi / n));
  std::vector<std::array<double, 2>> section;
  for (int j = 0; j < n; ++j)
    section.push_back({radius * std::cos(2 * kPi * j / n), radius * std::sin(2 * kPi * j / n)});
  return prism(section, {0.0, side_along, 2 * side_along});
}

TEST(IbPoints, DiagonalDecidesTheCountsOnSquareCells) {
  // L = 0.8 h: 1 x 1 has diagonal 1.13 h; cutting the longer side once gives 0.4 h x 0.8 h with
  // diagonal 0.89 h: the upper bound holds and the 0.4 h side is reported below h / 2.
  {
    const Grid g = square_cells(0.8 * kH, 0.8 * kH * (1 - 1e-3));
    const IbPointSet p = subdivide_quad_grid(g.x, g.rings, g.points, kH);
    EXPECT_EQ(p.counts_along, (std::vector<int>{2, 2}));
    EXPECT_EQ(p.counts_around, std::vector<int>(24, 1));
    EXPECT_LE(p.stats.max_edge, kH);
    EXPECT_NEAR(p.stats.min_edge, 0.4 * kH, 1e-12);
    EXPECT_EQ(p.stats.below_half_h, p.stats.points);
  }
  // L = 0.95 h: neither 1 x 2 (diagonal 1.06 h) nor 2 x 1 will do; 2 x 2 has sides 0.475 h. No
  // pair of counts meets both bounds here; the one that fails is the lower, by 5%.
  {
    const Grid g = square_cells(0.95 * kH, 0.95 * kH * (1 - 1e-3));
    const IbPointSet p = subdivide_quad_grid(g.x, g.rings, g.points, kH);
    EXPECT_EQ(p.counts_along, (std::vector<int>{2, 2}));
    EXPECT_EQ(p.counts_around, std::vector<int>(24, 2));
    EXPECT_LE(p.stats.max_edge, kH);
    EXPECT_NEAR(p.stats.min_edge / (0.5 * kH), 0.95 * (1 - 1e-3), 1e-9);
    EXPECT_EQ(p.stats.above_h, 0);
    EXPECT_NE(describe(p.stats).find("lower bound fails"), std::string::npos);
  }
  // L = 3.3 h: ceil gives 4 (0.825 h) and the diagonal 1.17 h asks for 5 x 5 (0.66 h, diagonal
  // 0.93 h): both bounds hold.
  {
    const Grid g = square_cells(3.3 * kH, 3.3 * kH * (1 - 1e-3));
    const IbPointSet p = subdivide_quad_grid(g.x, g.rings, g.points, kH);
    EXPECT_EQ(p.counts_along, (std::vector<int>{5, 5}));
    EXPECT_EQ(p.counts_around, std::vector<int>(24, 5));
    EXPECT_EQ(p.stats.below_half_h, 0);
    EXPECT_EQ(p.stats.above_h, 0);
  }
}

TEST(IbPoints, SubdivisionIsConformingAcrossQuadEdges) {
  // Every sub-triangle edge inside the surface is shared by exactly two sub-triangles; only the
  // two end rings have edges with one. A hanging vertex would leave interior edges with one.
  IbOptions keep;
  keep.keep_triangles = true;
  for (const auto& [name, g] :
       {std::pair{"torus sweep", lumen_torus()}, {"twisted sweep", lumen_twisted()}}) {
    const IbPointSet p = subdivide_quad_grid(g.x, g.rings, g.points, kH, keep);
    std::map<std::array<long, 3>, int> vertex;  // positions rounded to 1e-10 cm
    auto vid = [&](const Vec3& v) {
      const std::array<long, 3> k = {std::lround(v[0] * 1e10), std::lround(v[1] * 1e10),
                                     std::lround(v[2] * 1e10)};
      return vertex.emplace(k, static_cast<int>(vertex.size())).first->second;
    };
    std::map<std::pair<int, int>, int> edge_uses;
    for (long i = 0; i < p.size(); ++i) {
      int v[3];
      for (int k = 0; k < 3; ++k)
        v[k] = vid(at(p.triangles, 3 * i + k));
      for (int k = 0; k < 3; ++k)
        ++edge_uses[{std::min(v[k], v[(k + 1) % 3]), std::max(v[k], v[(k + 1) % 3])}];
    }
    long once = 0, twice = 0, more = 0;
    for (const auto& [e, n] : edge_uses)
      (n == 1 ? once : n == 2 ? twice : more)++;
    long ends = 0;
    for (const int n : p.counts_around)
      ends += 2 * n;
    EXPECT_EQ(once, ends) << name;
    EXPECT_EQ(more, 0) << name;
    // Euler: a tube (an annulus) has V - E + F = 0.
    EXPECT_EQ(static_cast<long>(vertex.size()) - (once + twice) + p.size(), 0) << name;
  }
}

TEST(IbPoints, IdsAreStableAndCountsFollowTheRule) {
  const Grid g = lumen_twisted();
  const IbPointSet p = subdivide_quad_grid(g.x, g.rings, g.points, kH);
  long sum_s = 0, sum_t = 0;
  for (const int n : p.counts_along)
    sum_s += n;
  for (const int n : p.counts_around)
    sum_t += n;
  EXPECT_EQ(p.size(), 2 * sum_s * sum_t);
  EXPECT_EQ(p.stats.points, p.size());
  for (long i = 0; i < p.size(); ++i) {
    ASSERT_EQ(p.id[i], i);
    double w = 0;
    for (int s = 0; s < 4; ++s) {
      EXPECT_GE(p.weight[4 * i + s], 0.0);
      w += p.weight[4 * i + s];
    }
    EXPECT_NEAR(w, 1.0, 1e-15);
  }
  const IbPointSet again = subdivide_quad_grid(g.x, g.rings, g.points, kH);
  EXPECT_EQ(again.id, p.id);
  EXPECT_EQ(again.x, p.x);
  EXPECT_EQ(again.weight, p.weight);
}

TEST(IbPoints, PositionsAndLinearFieldsInterpolateExactly) {
  const Grid g = lumen_twisted();
  const IbPointSet p = subdivide_quad_grid(g.x, g.rings, g.points, kH);
  std::vector<double> xp(3 * p.size());
  interpolate(p, g.x, xp);
  for (std::size_t i = 0; i < xp.size(); ++i)
    ASSERT_NEAR(xp[i], p.x[i], 1e-14);

  Eigen::Matrix3d A;
  A << 0.3, -1.2, 2.0, 0.7, 0.1, -0.4, -2.5, 1.1, 0.9;
  const Vec3 b(0.2, -0.7, 1.3);
  std::vector<double> v(g.x.size());
  for (long k = 0; k < g.rings * g.points; ++k) {
    const Vec3 vk = A * at(g.x, k) + b;
    for (int d = 0; d < 3; ++d)
      v[3 * k + d] = vk[d];
  }
  std::vector<double> vp(3 * p.size());
  interpolate(p, v, vp);
  double worst = 0;
  for (long i = 0; i < p.size(); ++i)
    worst = std::max(worst, (at(vp, i) - (A * at(p.x, i) + b)).norm());
  std::printf("[ measured ] linear field: largest interpolation error %.2e (values ~1)\n", worst);
  EXPECT_LT(worst, 1e-13);
}

TEST(IbPoints, SpreadKeepsTotalForceAndMoment) {
  for (const auto& [name, g] : {std::pair{"prism", lumen_prism()},
                                {"torus sweep", lumen_torus()},
                                {"twisted sweep", lumen_twisted()}}) {
    const IbPointSet p = subdivide_quad_grid(g.x, g.rings, g.points, kH);
    const std::vector<double> f = random_values(3 * p.size(), 11);
    std::vector<double> F(g.x.size());
    spread_to_nodes(p, f, F);
    std::vector<double> xp(3 * p.size());
    interpolate(p, g.x, xp);
    const Vec3 c(0.7, -3.0, 1.9);  // an arbitrary moment centre
    const Resultant on_points = resultant(xp, f, c), on_nodes = resultant(g.x, F, c);
    const double force_err = (on_nodes.force - on_points.force).norm() / on_points.force_scale;
    const double moment_err = (on_nodes.moment - on_points.moment).norm() / on_points.moment_scale;
    std::printf("[ measured ] %s: %ld random point forces: force error %.2e, moment error %.2e\n",
                name, p.size(), force_err, moment_err);
    EXPECT_LT(force_err, 1e-10) << name;
    EXPECT_LT(moment_err, 1e-10) << name;

    // Power consistency: the spread is the transpose of the interpolation.
    const std::vector<double> V = random_values(g.x.size(), 5);
    std::vector<double> vp(3 * p.size());
    interpolate(p, V, vp);
    double on_p = 0, on_n = 0, scale = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
      on_p += f[i] * vp[i], scale += std::abs(f[i]);
    for (std::size_t i = 0; i < F.size(); ++i)
      on_n += F[i] * V[i];
    EXPECT_LT(std::abs(on_p - on_n) / scale, 1e-12) << name;
  }
}

TEST(IbPoints, MomentIsKeptOnlyWhenPointsAreTheWeightedNodeAverage) {
  // Put each point at the bilinear image of its parametric centroid instead (xi = w1 + w2,
  // eta = w2 + w3, the weights' own mean parameters): on these non-parallelogram quads that is a
  // different place, and the same node forces no longer carry the points' moment.
  const Grid g = lumen_twisted();
  const IbPointSet p = subdivide_quad_grid(g.x, g.rings, g.points, kH);
  std::vector<double> moved(3 * p.size());
  double largest_shift = 0;
  for (long i = 0; i < p.size(); ++i) {
    const double* w = &p.weight[4 * i];
    const double xi = w[1] + w[2], eta = w[2] + w[3];
    const double N[4] = {(1 - xi) * (1 - eta), xi * (1 - eta), xi * eta, (1 - xi) * eta};
    Vec3 x = Vec3::Zero();
    for (int s = 0; s < 4; ++s)
      x += N[s] * at(g.x, p.node[4 * i + s]);
    for (int d = 0; d < 3; ++d)
      moved[3 * i + d] = x[d];
    largest_shift = std::max(largest_shift, (x - at(p.x, i)).norm());
  }
  const std::vector<double> f = random_values(3 * p.size(), 13);
  std::vector<double> F(g.x.size());
  spread_to_nodes(p, f, F);
  const Vec3 c(0.7, -3.0, 1.9);
  const Resultant on_moved = resultant(moved, f, c), on_nodes = resultant(g.x, F, c);
  const double moment_err = (on_nodes.moment - on_moved.moment).norm() / on_moved.moment_scale;
  std::printf("[ measured ] points off the weighted average by up to %.2e cm: moment error %.2e\n",
              largest_shift, moment_err);
  EXPECT_GT(largest_shift, 1e-6);
  EXPECT_GT(moment_err, 1e-9);
  EXPECT_LT((on_nodes.force - on_moved.force).norm() / on_moved.force_scale, 1e-12);
}

// The prism's quads split into triangles: the triangle path, barycentric weights.
struct TriangleSurface {
  std::vector<double> x;
  std::vector<std::array<int, 3>> triangles;
  double exact_area = 0;
};
TriangleSurface triangulated(const Grid& g) {
  TriangleSurface s{g.x, {}, g.exact_area};
  for (int r = 0; r + 1 < g.rings; ++r)
    for (int j = 0; j < g.points; ++j) {
      const int jn = (j + 1) % g.points;
      const int a = r * g.points + j, b = (r + 1) * g.points + j, c = (r + 1) * g.points + jn,
                d = r * g.points + jn;
      s.triangles.push_back({a, b, c});
      s.triangles.push_back({a, c, d});
    }
  return s;
}

TEST(IbPoints, TrianglesSubdivideWithBarycentricWeights) {
  const TriangleSurface s = triangulated(lumen_prism());
  IbOptions keep;
  keep.keep_triangles = true;
  const IbPointSet p = subdivide_triangles(s.x, s.triangles, kH, keep);
  long expected = 0;
  for (const int k : p.counts_per_triangle)
    expected += long(k) * k;
  EXPECT_EQ(p.size(), expected);
  EXPECT_NEAR(p.stats.total_area / s.exact_area, 1.0, 1e-10);
  expect_stats_match_triangles(p, kH, "triangles");
  EXPECT_EQ(p.stats.above_h, 0);
  std::printf("[ measured ] triangles: %s\n", describe(p.stats).c_str());

  std::vector<double> xp(3 * p.size());
  interpolate(p, s.x, xp);
  for (std::size_t i = 0; i < xp.size(); ++i)
    ASSERT_NEAR(xp[i], p.x[i], 1e-14);
  const std::vector<double> f = random_values(3 * p.size(), 17);
  std::vector<double> F(s.x.size());
  spread_to_nodes(p, f, F);
  const Vec3 c(-1.0, 2.0, 0.5);
  const Resultant on_points = resultant(xp, f, c), on_nodes = resultant(s.x, F, c);
  EXPECT_LT((on_nodes.force - on_points.force).norm() / on_points.force_scale, 1e-10);
  EXPECT_LT((on_nodes.moment - on_points.moment).norm() / on_points.moment_scale, 1e-10);

  IbOptions uniform;
  uniform.uniform_triangle_count = true;
  const IbPointSet q = subdivide_triangles(s.x, s.triangles, kH, uniform);
  const int k = q.counts_per_triangle.front();
  for (const int n : q.counts_per_triangle)
    EXPECT_EQ(n, k);
  EXPECT_EQ(q.size(), long(k) * k * static_cast<long>(s.triangles.size()));
  EXPECT_NEAR(q.stats.total_area / s.exact_area, 1.0, 1e-10);
}

TEST(IbPoints, BadInputIsRefused) {
  const Grid g = lumen_prism();
  auto message = [](auto&& f) -> std::string {
    try {
      f();
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message([&] { subdivide_quad_grid(g.x, 1, g.points, kH); }).find("at least 2 rings"),
            std::string::npos);
  EXPECT_NE(message([&] { subdivide_quad_grid(g.x, g.rings, 2, kH); }).find("at least 3"),
            std::string::npos);
  EXPECT_NE(message([&] {
              subdivide_quad_grid(g.x, g.rings - 1, g.points, kH);
            }).find("expected 3 per node"),
            std::string::npos);
  for (const double h : {0.0, -1.0, std::nan("")})
    EXPECT_NE(message([&] { subdivide_quad_grid(g.x, g.rings, g.points, h); }).find("positive"),
              std::string::npos);
  // An h in the wrong unit (3.6e-6 cm) would ask for about 1e12 points: refused, not allocated.
  EXPECT_NE(
      message([&] { subdivide_quad_grid(g.x, g.rings, g.points, 3.6e-6); }).find("above the limit"),
      std::string::npos);
  std::vector<double> x = g.x;
  for (int d = 0; d < 3; ++d)
    x[3 * 1 + d] = x[d];  // node 1 onto node 0
  EXPECT_NE(message([&] {
              subdivide_quad_grid(x, g.rings, g.points, kH);
            }).find("ring 0, column 0 is degenerate"),
            std::string::npos);

  const IbPointSet p = subdivide_quad_grid(g.x, g.rings, g.points, kH);
  std::vector<double> small(3);
  std::vector<double> out(3 * p.size());
  EXPECT_THROW(interpolate(p, small, out), InputError);
  EXPECT_THROW(spread_to_nodes(p, small, out), InputError);
  const std::vector<std::array<int, 3>> tri = {{0, 1, 99999}};
  EXPECT_THROW(subdivide_triangles(g.x, tri, kH), InputError);
}

}  // namespace
}  // namespace urosim::geometry
