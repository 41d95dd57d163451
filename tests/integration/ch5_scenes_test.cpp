// The chapter-5 scenes (configs/ch5_*_quick.yaml) run end to end: ureter mesh, fixed ends,
// intra-abdominal pressure, a travelling contraction, lumen contact and the ureter diagnostics.
// The whole pulse (the calibrated peak, the pulse length, Fig 5.6) is ch5_pulse_test.cpp's, `long`;
// these hold invariants over the first 0.25 s, when the contraction has loaded the first rings
// (about 20-40 s on 2 cores each):
// - the energy balance closes to round-off (the work terms use the midpoint velocity: measured
//   7e-15 over a whole 3.5 s run), bound 1e-9;
// - with the ends held and the IAP on, no section centre drifts more than 0.05 cm (acceptance 2's
//   bound; measured 0.012 cm over the whole quick pulse);
// - the files a complete run names exist and the partial ones are gone.
#include <cmath>
#include <filesystem>

#include "integration/solid_run.hpp"

namespace urosim::testing {
namespace {

void check_short_run(const std::string& scene) {
  const SolidRun r = run_solid(scene, {"time.end=0.25 s"}, std::filesystem::path(scene).stem());
  ASSERT_EQ(r.status, 0) << r.log;
  EXPECT_LT(r.result("energy_imbalance_relative"), 1e-9);
  EXPECT_LT(r.result("max_centre_drift_cm"), 0.05);
  EXPECT_GT(r.result("max_outer_radial_displacement_cm"), 0.0);
  EXPECT_LT(r.result("min_lumen_area_fraction"), 1.0);
  for (const char* f : {"rings.csv", "probes.csv", "mesh.msh", "fields.xdmf"})
    EXPECT_TRUE(std::filesystem::exists(r.out / f)) << f;
  for (const char* f : {"rings.part.csv", "probes.part.csv"})
    EXPECT_FALSE(std::filesystem::exists(r.out / f)) << f;
  EXPECT_TRUE(r.summary["effects"]["contact"]) << "contact share missing";
}

TEST(Ch5Scenes, TimeWindowQuickRunsAndBalancesEnergy) {
  check_short_run("configs/ch5_time_window_quick.yaml");
}

TEST(Ch5Scenes, ConstantForceQuickRunsAndBalancesEnergy) {
  check_short_run("configs/ch5_constant_force_quick.yaml");
}

}  // namespace
}  // namespace urosim::testing
