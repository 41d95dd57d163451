// The coupled solid's lumen openings (fluid/solid_lumen.hpp) against the exact polygon.
#include <gtest/gtest.h>

#include <cmath>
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

}  // namespace
}  // namespace urosim::fluid
