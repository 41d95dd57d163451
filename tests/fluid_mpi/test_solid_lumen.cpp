// The coupled solid's lumen (fluid/solid_lumen.hpp): its openings against the exact polygon, and
// the moving lumen the diagnostics measure against the rings it is blended from.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "fluid/solid_lumen.hpp"

namespace urosim::fluid {
namespace {

// Two rings of a square lumen (side 0.2 cm, centred on the z axis) at z = 0 and z = 1, the
// second tilted by `tilt` rad about the x axis.
coupler::LumenOutline square(double tilt) {
  coupler::LumenOutline o;
  o.rings = 2;
  o.columns = 4;
  const double c[4][2] = {{0.1, 0.1}, {-0.1, 0.1}, {-0.1, -0.1}, {0.1, -0.1}};
  for (int r = 0; r < 2; ++r)
    for (const auto& p : c) {
      const double z = r == 0 ? 0.0 : 1.0 + p[1] * std::sin(tilt);
      o.x.insert(o.x.end(), {p[0], r == 0 ? p[1] : p[1] * std::cos(tilt), z});
    }
  return o;
}

TEST(SolidLumen, OpeningIsTheRingsPolygonNearItsPlane) {
  const auto o = square(0);
  const auto lo = lumen_opening(o, 0, 0.05);
  EXPECT_TRUE(lo({0.0, 0.0, 0.0}));
  EXPECT_TRUE(lo({0.099, -0.099, 0.0}));
  EXPECT_FALSE(lo({0.101, 0.0, 0.0}));
  EXPECT_FALSE(lo({0.0, -0.101, 0.0}));
  EXPECT_TRUE(lo({0.05, 0.05, 0.04}));   // within the reach of the plane
  EXPECT_FALSE(lo({0.05, 0.05, 0.06}));  // beyond it
  EXPECT_FALSE(lo({0.0, 0.0, 1.0}));     // the other end
}

TEST(SolidLumen, TiltedRingProjectsAlongItsNormal) {
  const double tilt = 5 * std::numbers::pi / 180;
  const auto hi = lumen_opening(square(tilt), 1, 0.05);
  // On the face z = 1: a point at y projects onto the ring at y / cos(tilt) (to first order).
  EXPECT_TRUE(hi({0.0, 0.0, 1.0}));
  EXPECT_TRUE(hi({0.0, 0.099, 1.0}));
  EXPECT_FALSE(hi({0.0, 0.1005, 1.0}));
  EXPECT_FALSE(hi({0.101, 0.0, 1.0}));
}

// A round tube of radius r along z from 0 to `length` (rings every length / (rings - 1), m
// columns), its arc lengths offset by `arc0`; ring k's nodes scaled about the axis by scale(k).
coupler::LumenOutline tube(int rings, int m, double r, double length, double arc0,
                           const std::function<double(int)>& scale) {
  coupler::LumenOutline o;
  o.rings = rings;
  o.columns = m;
  for (int k = 0; k < rings; ++k) {
    const double z = length * k / (rings - 1);
    o.arc.push_back(arc0 + z);
    for (int j = 0; j < m; ++j) {
      const double a = 2 * std::numbers::pi * j / m;
      o.x.insert(o.x.end(), {scale(k) * r * std::cos(a), scale(k) * r * std::sin(a), z});
    }
  }
  return o;
}

TEST(SolidLumen, PlaceIsTheArcLengthInsideTheBlendedSection) {
  const auto o = tube(5, 32, 0.1, 1.0, 2.0, [](int) { return 1.0; });
  SolidLumen lumen(o);
  EXPECT_DOUBLE_EQ(lumen.range()[0], 2.0);
  EXPECT_DOUBLE_EQ(lumen.range()[1], 3.0);
  const auto p = lumen.place({0.05, 0.0, 0.3}, 0, 0);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->axial, 2.3, 1e-12);
  EXPECT_NEAR(p->tangent[2], 1.0, 1e-12);
  EXPECT_TRUE(lumen.place({0.0, 0.099, 0.7}, 0, 0));
  EXPECT_FALSE(lumen.place({0.0, 0.101, 0.7}, 0, 0));  // outside the wall
  EXPECT_FALSE(lumen.place({0.0, 0.0, -0.01}, 0, 0));  // before the first ring
  EXPECT_FALSE(lumen.place({0.0, 0.0, 1.01}, 0, 0));   // past the last
  // The core: farther than the inset from the polygon (the 32-gon's inradius 0.0995 cm).
  EXPECT_TRUE(lumen.place({0.069, 0.0, 0.5}, 0, 0.03)->core);
  EXPECT_FALSE(lumen.place({0.071, 0.0, 0.5}, 0, 0.03)->core);
}

TEST(SolidLumen, FollowsTheRingsAsTheyMove) {
  // Ring 2 of 5 (at z = 0.5) closes to a tenth of its radius; the tube moves 0.3 cm along y.
  auto o = tube(5, 32, 0.1, 1.0, 0.0, [](int) { return 1.0; });
  SolidLumen lumen(o);
  const auto moved = tube(5, 32, 0.1, 1.0, 0.0, [](int k) { return k == 2 ? 0.1 : 1.0; });
  std::vector<double> x = moved.x;
  for (std::size_t i = 1; i < x.size(); i += 3)
    x[i] += 0.3;
  lumen.update(x);
  EXPECT_FALSE(lumen.place({0.0, 0.0, 0.5}, 0, 0));  // where the tube was
  EXPECT_TRUE(lumen.place({0.0, 0.3, 0.5}, 0, 0));
  EXPECT_FALSE(lumen.place({0.02, 0.3, 0.5}, 0, 0));  // the closed section: radius 0.01
  // Halfway to the open ring the blended radius is 0.055.
  EXPECT_TRUE(lumen.place({0.05, 0.3, 0.375}, 0, 0));
  EXPECT_FALSE(lumen.place({0.06, 0.3, 0.375}, 0, 0));
  // The volume the cells of a fine grid count is the blended sections' (frustums between the
  // polygons), within the grid's resolution.
  const double h = 0.004;
  double counted = 0;
  for (double z = h / 2; z < 1; z += h)
    for (double yy = 0.3 - 0.1 + h / 2; yy < 0.4; yy += h)
      for (double xx = -0.1 + h / 2; xx < 0.1; xx += h)
        if (lumen.place({xx, yy, z}, 0, 0)) counted += h * h * h;
  const double polygon = 16 * std::sin(2 * std::numbers::pi / 32) * 0.01;  // the 32-gon's area
  // Between rings of radii a and b the blended section's area is a quadratic in the fraction:
  // the mean of a^2, ab, b^2 over 3, times the polygon's at radius 1, per unit length.
  const auto frustum = [&](double a, double b) { return polygon * (a * a + a * b + b * b) / 3; };
  const double exact = 0.25 * (2 * frustum(1, 1) + 2 * frustum(1, 0.1));
  EXPECT_NEAR(counted / exact, 1.0, 0.01);
  std::vector<std::array<double, 3>> line;
  std::vector<double> axial;
  lumen.centre_line(0.05, 0, line, axial);
  ASSERT_EQ(line.size(), 21u);
  EXPECT_NEAR(line[10][1], 0.3, 1e-12);
  EXPECT_NEAR(axial.back(), 1.0, 1e-12);
}

}  // namespace
}  // namespace urosim::fluid
