// The ureter's lumen as a wall (common/geometry/swept_lumen.hpp): which points are inside, its
// IB points' area and normals, on a straight line and on a bend.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "common/geometry/swept_lumen.hpp"
#include "common/geometry/wall_shapes.hpp"

namespace urosim::geometry {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

Centerline z_axis(double length) {
  std::vector<Vector3d> p;
  for (int k = 0; k <= 4; ++k)
    p.emplace_back(0, 0, length * k / 4);
  return Centerline(p, "z axis");
}

// A quarter circle of radius R in the (y, z) plane, from the origin, starting along +z.
Centerline bend(double R, int n) {
  std::vector<Vector3d> p;
  for (int k = 0; k <= n; ++k) {
    const double a = 0.5 * kPi * k / n;
    p.emplace_back(0, R * (1 - std::cos(a)), R * std::sin(a));
  }
  return Centerline(p, "bend");
}

TEST(SweptLumen, StraightCircleInsideOutsideAndEnds) {
  const SweptLumen lumen(z_axis(2.0), CrossSection::circle(0.1, 0.25), 0.5, 64, {0.0, 2.0},
                         {0.3, -0.2, 1.0});
  // The 64-gon's inner radius is 0.1 cos(pi / 64) = 0.09988 cm.
  for (const double a : {0.0, 0.7, 2.0, 4.4}) {
    const double c = std::cos(a), s = std::sin(a);
    EXPECT_TRUE(lumen.contains({0.3 + 0.0998 * c, -0.2 + 0.0998 * s, 1.9}));
    EXPECT_FALSE(lumen.contains({0.3 + 0.1001 * c, -0.2 + 0.1001 * s, 1.9}));
  }
  EXPECT_TRUE(lumen.contains({0.3, -0.2, 1.0}));  // the opening on the end's plane
  EXPECT_TRUE(lumen.contains({0.3, -0.2, 3.0}));
  EXPECT_FALSE(lumen.contains({0.3, -0.2, 0.999}));  // beyond the ends
  EXPECT_FALSE(lumen.contains({0.3, -0.2, 3.001}));
  EXPECT_NEAR(lumen.max_radius(), 0.1, 1e-12);
  // The nearest point's arc length, measured from the line's start (before the offset).
  for (const double z : {1.0, 1.37, 2.5, 3.0})
    EXPECT_NEAR(*lumen.arc_length_of({0.35, -0.2, z}), z - 1.0, 1e-9);
}

// grow < 0 narrows the section by that distance: the lumen's core, away from the wall.
TEST(SweptLumen, ANegativeGrowIsTheCoreOfTheSection) {
  const SweptLumen lumen(z_axis(2.0), CrossSection::circle(0.1, 0.25), 0.5, 64, {0.0, 2.0},
                         {0.3, -0.2, 1.0});
  for (const double a : {0.0, 0.7, 2.0, 4.4}) {
    const double c = std::cos(a), s = std::sin(a);
    // The 64-gon's inner radius 0.09988 cm, less 0.03: 0.06988.
    EXPECT_TRUE(lumen.contains({0.3 + 0.0698 * c, -0.2 + 0.0698 * s, 1.0}, -0.03));
    EXPECT_FALSE(lumen.contains({0.3 + 0.0701 * c, -0.2 + 0.0701 * s, 1.9}, -0.03));
    // A shrink is searched from every gap: a point on a ring's plane is still found.
    EXPECT_TRUE(lumen.contains({0.3 + 0.0698 * c, -0.2 + 0.0698 * s, 2.0}, -0.03));
  }
  EXPECT_FALSE(lumen.contains({0.3, -0.2, 1.9}, -0.2));  // narrower than the lumen: nothing
}

TEST(SweptLumen, PointsTileThePolygonTubeWithOutwardNormals) {
  const int n = 48;
  const SweptLumen lumen(z_axis(1.5), CrossSection::circle(0.1, 0.25), 0.5, n, {0.0, 1.5});
  const double h = 0.01;
  const WallSurface w = lumen.surface(h);
  // The polygon tube's area exactly: the quads are flat.
  const double perimeter = 2 * n * 0.1 * std::sin(kPi / n);
  double total = 0;
  for (const double a : w.points.area)
    total += a;
  EXPECT_NEAR(total, perimeter * 1.5, 1e-12 * perimeter * 1.5);
  EXPECT_LE(w.points.stats.max_edge, h * (1 + 1e-12));
  for (long p = 0; p < w.points.size(); ++p) {
    const Vector3d x(&w.points.x[3 * p]), nrm(&w.normal[3 * p]);
    const Vector3d radial = Vector3d(x[0], x[1], 0).normalized();
    EXPECT_NEAR(nrm.norm(), 1.0, 1e-12);
    EXPECT_GT(nrm.dot(radial), std::cos(kPi / n) - 1e-9);  // the face normal, outward
    EXPECT_NEAR(nrm[2], 0.0, 1e-12);
  }
}

// Pappus: a tube of radius r swept along an arc of length L (r below the bend's radius) holds
// pi r^2 L. Counted on a lattice, the polygon's area pi r^2 (sin(2 pi / n) n / (2 pi)).
TEST(SweptLumen, OnABendTheLumenHoldsPappusVolume) {
  const double R = 2.0, r = 0.1;
  const int n = 32;
  const Centerline line = bend(R, 24);
  const SweptLumen lumen(line, CrossSection::circle(r, 0.25), 0.2, n, {0.0, line.length()});
  const double area = 0.5 * n * r * r * std::sin(2 * kPi / n);
  const double d = 0.01;
  long inside = 0;
  const auto b = lumen.bounds();
  for (double x = b[0][0] + d / 2; x < b[1][0]; x += d)
    for (double y = b[0][1] + d / 2; y < b[1][1]; y += d)
      for (double z = b[0][2] + d / 2; z < b[1][2]; z += d)
        inside += lumen.contains({x, y, z}) ? 1 : 0;
  const double volume = inside * d * d * d, exact = area * 0.5 * kPi * R;
  // The lattice's error at the surface (d / r = 10%, averaging out over 3000 surface cells) and the
  // chords between rings (the sagitta 0.2^2 / (8 R) = 2.5e-3 cm over r: under 2.5% of the area, in
  // part cancelled).
  EXPECT_NEAR(volume / exact, 1.0, 0.01) << volume / exact;
  // A point off the line by 0.9 r along the frame's u axis is inside; by 1.1 r, outside.
  const Frame f = lumen.line().frame(1.3);
  const auto at = [&](double t) {
    const Vector3d p = f.position + t * f.u;
    return std::array<double, 3>{p[0], p[1], p[2]};
  };
  EXPECT_TRUE(lumen.contains(at(0.9 * r)));
  EXPECT_FALSE(lumen.contains(at(1.1 * r)));
}

TEST(SweptLumen, AsAWallShape) {
  WallShape s;
  s.kind = WallShape::Kind::kUreter;
  s.lumen = std::make_shared<SweptLumen>(z_axis(1.0), CrossSection::star(), 0.5, 30,
                                         std::array<double, 2>{0.0, 1.0});
  s.radius = s.lumen->max_radius();
  EXPECT_TRUE(in_lumen(s, {0, 0, 0.5}));
  EXPECT_FALSE(in_lumen(s, {0.2, 0, 0.5}));
  const WallSurface w = make_wall(s, 0.01);
  EXPECT_GT(w.points.size(), 0);
  EXPECT_EQ(w.normal.size(), w.points.x.size());
}

}  // namespace
}  // namespace urosim::geometry
