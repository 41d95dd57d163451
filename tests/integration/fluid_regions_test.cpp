// Region boundaries (issue 4, test 8): the inlet face of the channel split into an opening (a
// polygon over the lower half of x_lo) at one pressure and the rest at another. At Re ~ 1e-6 the
// flow is Stokes flow, linear in the boundary pressures, so the two regions must drive exactly
// the flow the whole-face cases imply: Q(p, 0) + Q(0, p) = Q(p, p) = Q of the face without
// regions; and the mirror-image split gives the mirror-image flow.
#include "common/error.hpp"
#include "fluid_run.hpp"

namespace urosim::testing {
namespace {

// mu = 1000 P: velocities ~ 1e-3 cm/s over 1 cm, Re ~ 1e-6. The step balances Crank-Nicolson's
// damping of the slowest and stiffest modes (2 / sqrt(lambda_min lambda_max)).
const std::vector<std::string> kStokes{"fluid.viscosity=1000 P", "time.fluid_dt=17 us",
                                       "time.end=0.2 s", "fluid.checkpoint.every=0"};

std::string inlet(const std::string& lower_half, const std::string& rest, bool upper = false) {
  const std::string poly = upper ? "[[0,0.5,0],[0,1,0],[0,1,0.25],[0,0.5,0.25]]"
                                 : "[[0,0,0],[0,0.5,0],[0,0.5,0.25],[0,0,0.25]]";
  return cat("fluid.boundaries.x_lo=[{region: {polygon: ", poly, "}, pressure: ", lower_half,
             "}, {pressure: ", rest, "}]");
}

FluidRun run(const std::vector<std::string>& extra, const std::string& name) {
  auto sets = kStokes;
  sets.insert(sets.end(), extra.begin(), extra.end());
  auto r = run_fluid("configs/poiseuille_channel.yaml", sets, name, 2);
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_TRUE(r.summary["results"]["steady"].as<bool>()) << name;
  return r;
}

TEST(FluidRegions, TwoPressuresOnOneFaceDriveTheFlowTheyImply) {
  const auto whole = run({"fluid.boundaries.x_lo={pressure: 8 Ba}"}, "fluid_regions_whole");
  const auto same = run({inlet("8 Ba", "8 Ba")}, "fluid_regions_same");
  const auto lower = run({inlet("8 Ba", "0 Ba")}, "fluid_regions_lower");
  const auto upper = run({inlet("0 Ba", "8 Ba")}, "fluid_regions_upper");
  // The upper half at 8 Ba again, now as the region and the lower half as the rest.
  const auto upper_region = run({inlet("8 Ba", "0 Ba", true)}, "fluid_regions_upper_region");
  const double q = whole.result("flow_rate_outlet");
  // One pressure on both regions is the face without regions, to the solver's round-off.
  EXPECT_NEAR(same.result("flow_rate_outlet") / q, 1.0, 1e-12);
  // Superposition of the two regions' flows (Stokes: linear, to O(Re)).
  const double q1 = lower.result("flow_rate_outlet"), q2 = upper.result("flow_rate_outlet");
  EXPECT_GT(q1, 0.2 * q);
  EXPECT_GT(q2, 0.2 * q);
  EXPECT_NEAR((q1 + q2) / q, 1.0, 1e-5);
  // The same layout through the other region: the same flow.
  EXPECT_LT(relative_difference(read_h5(upper_region.out / "checkpoint.h5", "/fields/u"),
                                read_h5(upper.out / "checkpoint.h5", "/fields/u")),
            1e-12);
  // The lower half at 8 Ba is the mirror image (y -> 1 - y) of the upper half at 8 Ba.
  EXPECT_NEAR(q2 / q1, 1.0, 1e-9);
  const auto a = read_h5(lower.out / "checkpoint.h5", "/fields/u");
  const auto b = read_h5(upper.out / "checkpoint.h5", "/fields/u");
  ASSERT_EQ(a.size(), b.size());
  // u: (nz, ny, nx + 1) = (2, 16, 5); mirror j -> 15 - j.
  const int nx = 5, ny = 16;
  double diff = 0, scale = 0;
  for (std::size_t n = 0; n < a.size(); ++n) {
    const int i = static_cast<int>(n % nx), j = static_cast<int>(n / nx % ny),
              k = static_cast<int>(n / (nx * ny));
    diff = std::max(diff, std::abs(a[n] - b[(k * ny + (ny - 1 - j)) * nx + i]));
    scale = std::max(scale, std::abs(a[n]));
  }
  EXPECT_LT(diff / scale, 1e-9);
}

}  // namespace
}  // namespace urosim::testing
