// Swept surfaces (common/geometry/swept_surface.hpp): a cylinder along a straight line, rings
// normal to a circular arc, wall layers, the lumen quad grid, ring spacing, bend refusal.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/geometry/swept_surface.hpp"

namespace urosim::geometry {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

Centerline z_axis(double length, int n) {
  std::vector<Vector3d> p;
  for (int k = 0; k <= n; ++k)
    p.emplace_back(0, 0, length * k / n);
  return Centerline(p, "z axis");
}

Centerline arc(double r, double angle, int n) {
  std::vector<Vector3d> p;
  for (int k = 0; k <= n; ++k)
    p.emplace_back(r * std::cos(angle * k / n), r * std::sin(angle * k / n), 0.0);
  return Centerline(p, "arc");
}

TEST(SweptSurfaceCylinder, CircleAlongAStraightLineIsExact) {
  const CrossSection cs = CrossSection::circle(0.2, 0.3);
  const Centerline line = z_axis(8.0, 16);
  const SweptSurface w(cs, line, SweptSurface::uniform_rings(line.length(), 0.1), 32);
  ASSERT_EQ(w.rings(), 81);
  ASSERT_EQ(w.points(), 32);
  for (int k = 0; k < w.rings(); ++k)
    for (int j = 0; j < w.points(); ++j) {
      const double t = 2 * kPi * j / 32, z = 0.1 * k;
      EXPECT_NEAR((w.inner(k, j) - Vector3d(0.2 * std::cos(t), 0.2 * std::sin(t), z)).norm(), 0,
                  1e-12);
      EXPECT_NEAR((w.outer(k, j) - Vector3d(0.3 * std::cos(t), 0.3 * std::sin(t), z)).norm(), 0,
                  1e-12);
      EXPECT_NEAR((w.layer(k, j, 0.5) - Vector3d(0.25 * std::cos(t), 0.25 * std::sin(t), z)).norm(),
                  0, 1e-12);
    }
  EXPECT_EQ(w.layer(3, 5, 0.0), w.inner(3, 5));
  EXPECT_EQ(w.layer(3, 5, 1.0), w.outer(3, 5));
}

TEST(SweptSurfaceArc, RingsAreNormalToTheTangent) {
  const double r = 3.0;
  const Centerline line = arc(r, kPi, 1000);
  const CrossSection cs = CrossSection::star();
  const SweptSurface w(cs, line, SweptSurface::uniform_rings(line.length(), 0.35), 40);
  for (int k = 0; k < w.rings(); ++k) {
    const Frame& f = w.frame(k);
    const double phi = w.arc_length(k) / r;
    EXPECT_NEAR((f.position - Vector3d(r * std::cos(phi), r * std::sin(phi), 0)).norm(), 0, 1e-10);
    for (int j = 0; j < w.points(); ++j) {
      for (const Vector3d& q : {w.inner(k, j), w.outer(k, j), w.layer(k, j, 0.3)})
        EXPECT_NEAR((q - f.position).dot(f.tangent), 0, 1e-10);
      const Eigen::Vector2d uv = w.section_points().outer[j];
      EXPECT_NEAR((w.outer(k, j) - f.position).norm(), uv.norm(), 1e-12);
    }
  }
}

TEST(SweptSurfaceGrid, LumenQuadsArePeriodicAndFaceTheWall) {
  const CrossSection cs = CrossSection::circle(0.2, 0.3);
  const SweptSurface w(cs, z_axis(2.0, 8), {0.0, 0.5, 1.2, 2.0}, 12);
  const auto quads = w.lumen_quads();
  ASSERT_EQ(quads.size(), 3u * 12u);
  const auto& x = w.lumen_points();
  ASSERT_EQ(x.size(), 4u * 12u);
  EXPECT_EQ(w.index(1, 12), w.index(1, 0));
  EXPECT_EQ(w.index(1, -1), w.index(1, 11));
  double area = 0;
  for (const auto& q : quads) {
    for (int i : q)
      EXPECT_TRUE(i >= 0 && i < static_cast<int>(x.size()));
    const Vector3d n = (x[q[2]] - x[q[0]]).cross(x[q[3]] - x[q[1]]);  // twice the area normal
    const Vector3d centre = 0.25 * (x[q[0]] + x[q[1]] + x[q[2]] + x[q[3]]);
    EXPECT_GT(n.dot(Vector3d(centre.x(), centre.y(), 0)), 0);  // away from the axis
    area += 0.5 * n.norm();
  }
  // The lumen of a 12-gon prism: perimeter x length.
  EXPECT_NEAR(area, 12 * 2 * 0.2 * std::sin(kPi / 12) * 2.0, 1e-12);
  // The last quad of a ring closes the contour.
  EXPECT_EQ(quads[11][1], w.index(0, 0));
}

TEST(SweptSurfaceRings, UniformSpacingNoLongerThanTheElementSize) {
  const auto s = SweptSurface::uniform_rings(21.0, 0.7);  // the thesis's Mesh 4: 31 rings
  ASSERT_EQ(s.size(), 31u);
  EXPECT_EQ(s.front(), 0.0);
  EXPECT_EQ(s.back(), 21.0);
  for (std::size_t k = 1; k < s.size(); ++k)
    EXPECT_NEAR(s[k] - s[k - 1], 0.7, 1e-12);
  const auto t = SweptSurface::uniform_rings(20.0, 0.7);
  EXPECT_EQ(t.size(), 30u);
  EXPECT_LE(t[1] - t[0], 0.7);
  EXPECT_NE(error_of([] { SweptSurface::uniform_rings(20.0, 0.0); }).find("element size"),
            std::string::npos);
}

TEST(SweptSurfaceChecks, RefusesBendsAndBadRings) {
  const Centerline tight = arc(0.2, kPi, 200);
  const std::string e = error_of([&] {
    (void)SweptSurface(CrossSection::star(), tight,
                       SweptSurface::uniform_rings(tight.length(), 0.1), 20);
  });
  ASSERT_EQ(e.find("arc: bend of radius "), 0u) << e;
  EXPECT_NEAR(std::stod(e.substr(20)), 0.2, 1e-3) << e;
  EXPECT_NE(e.find("outer radius 0.25 cm"), std::string::npos) << e;
  const Centerline line = z_axis(2.0, 8);
  const CrossSection cs = CrossSection::star();
  EXPECT_NE(error_of([&] {
              (void)SweptSurface(cs, line, {0.0, 1.0, 0.5}, 20);
            }).find("increasing"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              (void)SweptSurface(cs, line, {0.0, 2.5}, 20);
            }).find("off the line"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              (void)SweptSurface(cs, line, {0.0, 2.0}, 2);
            }).find("at least 3 points"),
            std::string::npos);
}

TEST(SweptSurfaceDefault, StarAlongTheDefaultLineStaysInTheBox) {
  const Centerline line = Centerline::read_csv(std::filesystem::path(UROSIM_SOURCE_DIR) /
                                               "configs/geometry/centerline_default.csv");
  const SweptSurface w(CrossSection::star(), line, SweptSurface::uniform_rings(line.length(), 0.7),
                       61);
  EXPECT_EQ(w.rings(), 34);
  for (const Vector3d& q : w.outer_points()) {
    EXPECT_LE(std::abs(q.x()), 0.25 + 1e-12);
    EXPECT_LE(std::abs(q.y()), 2.0);
    EXPECT_GT(q.z(), -1e-12);
    EXPECT_LT(q.z(), 22.5 + 1e-12);
  }
  // Lumen points lie strictly between the centre line and the outer contour along their ray.
  for (int k = 0; k < w.rings(); ++k)
    for (int j = 0; j < w.points(); ++j) {
      const Frame& f = w.frame(k);
      EXPECT_LT((w.inner(k, j) - f.position).norm(), (w.outer(k, j) - f.position).norm());
    }
}

}  // namespace
}  // namespace urosim::geometry
