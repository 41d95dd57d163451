// Acceptance 2's lateral load (configs/ch5_iap_lateral_load.yaml): a free 4 cm ureter segment
// under gravity across it. Without the intra-abdominal pressure it falls freely: the section
// centres drift g t^2 / 2 = 4.905 cm by 0.1 s (to 1%: the last step may end up to one dt past
// 0.1 s, 5e-4 relative). With the spring law (K = 100 dyn/cm per node) the drift stays near the
// static m g / K of a middle ring, 0.029 cm; undamped, the first swing reaches about twice that,
// and the wall's flexing adds to it (measured 0.070 cm): bound 0.1 cm, 2% of the free fall. The
// constant law (100 dyn per node, ~35x a node's weight) holds it within its smoothing length
// (measured 5.5e-4 cm; bound 0.01 cm).
#include <cmath>

#include "integration/solid_run.hpp"

namespace urosim::testing {
namespace {

constexpr const char* kScene = "configs/ch5_iap_lateral_load.yaml";

TEST(Ch5Iap, WithoutItTheSegmentFallsFreely) {
  const SolidRun r = run_solid(
      kScene, {"solid.effects=[{gravity: {acceleration: [0, -981 cm/s2, 0]}}]"}, "ch5_iap_none");
  ASSERT_EQ(r.status, 0) << r.log;
  const double t = 0.1, free_fall = 0.5 * 981.0 * t * t;
  EXPECT_NEAR(r.result("max_centre_drift_cm") / free_fall, 1.0, 0.01);
}

TEST(Ch5Iap, TheSpringLawBoundsTheDrift) {
  const SolidRun r = run_solid(kScene, {}, "ch5_iap_spring");
  ASSERT_EQ(r.status, 0) << r.log;
  const double drift = r.result("max_centre_drift_cm");
  EXPECT_LT(drift, 0.1);
  EXPECT_GT(drift, 0.5 * 0.029);  // it does move: the static drift of a middle ring
}

TEST(Ch5Iap, TheConstantLawHoldsItWithinTheSmoothingLength) {
  const SolidRun r = run_solid(kScene, {"solid.effects.1.intra_abdominal_pressure.law=constant"},
                               "ch5_iap_constant");
  ASSERT_EQ(r.status, 0) << r.log;
  EXPECT_LT(r.result("max_centre_drift_cm"), 0.01);
}

}  // namespace
}  // namespace urosim::testing
