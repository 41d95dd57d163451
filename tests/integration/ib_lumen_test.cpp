// Walls that hold a lumen's pressure (issue 5): a lumen driven through its opening on a box face
// (`region: lumen`) against Hagen-Poiseuille, and the ureter's rigid lumen (a swept star) on a
// reduced domain derived from it, against the whole box and against its own flux conservation.
// The figures come from the lumen_flow diagnostic (fluid/lumen_diagnostics.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/error.hpp"
#include "integration/fluid_run.hpp"

namespace urosim::testing {
namespace {

// ib_tube_opening.yaml: R = 0.5 cm, mu = 1 P, 1 Ba over L = 2 cm, so G = 0.5 dyn/cm3.
TEST(IbLumen, TubeDrivenThroughItsOpeningMatchesHagenPoiseuille) {
  const FluidRun r = run_fluid("configs/ib_tube_opening.yaml", {}, "ib_tube_opening");
  ASSERT_EQ(r.status, 0) << r.log;
  const double G = 0.5, R = 0.5, mu = 1.0;
  const double u_max = G * R * R / (4 * mu), q = M_PI * G * std::pow(R, 4) / (8 * mu);
  const double u = r.result("lumen_centre_line_max_velocity");
  const double flow = r.result("lumen_flow_rate_middle");
  std::printf("tube opening: u_max %.5g (exact %.5g), Q %.5g (exact %.5g), |grad p| max %.4g\n", u,
              u_max, flow, q, r.result("lumen_pressure_gradient_max"));
  // 16 cells across: measured 0.1% on u_max and 1.9% on Q (the lumen's cells are a staircase of
  // the circle; the IB pipe's first-order wall shift is retracted away, README).
  EXPECT_NEAR(u / u_max, 1.0, 0.03);
  EXPECT_NEAR(flow / q, 1.0, 0.05);
  // Eq 6.2's mean is half the maximum in a round pipe: the section's true mean agrees (2%).
  EXPECT_NEAR(
      r.result("lumen_bolus_velocity_section_mean") / r.result("lumen_bolus_velocity_eq_6_2"), 1.0,
      0.05);
  // The line's largest gradient: G in the developed flow, 8% above it 0.19 cm from the inlet
  // where the opening's pressure meets the wall's kernel (the kernel is truncated at the face).
  EXPECT_NEAR(r.result("lumen_pressure_gradient_max") / G, 1.0, 0.15);
  // Steady flow through a wall that holds: no reflux, one flux along the lumen (measured 2%).
  EXPECT_EQ(r.result("lumen_reflux_volume"), 0.0);
  EXPECT_LT((r.result("lumen_flow_rate_max") - r.result("lumen_flow_rate_min")) / flow, 0.05);
  // The wall carries the pressure difference: `auto` takes the CG (the loop stalls at its cap).
  EXPECT_EQ(r.summary["immersed_boundary"]["method"].as<std::string>(), "conjugate_gradient");
}

// The ureter's lumen on a 2 cm straight line (Stokes, mu 1 P: r^2 / nu = 0.006 s, steady by
// 0.03 s), Domain 1's cross-section cells (0.0156 cm) and 4x longer cells along it; the drag
// outside the lumen off (a relaxation time of 1e9 s), unless `drag`.
std::vector<std::string> straight_ureter(bool drag = false) {
  return {drag ? "fluid.effects.0.rigid_wall.outside_drag={relaxation_time: 1e-6 s, offset: 0}"
               : "fluid.effects.0.rigid_wall.outside_drag={relaxation_time: 1e9 s, offset: 0}",
          "fluid.grid.cells=[32, 32, 32]",
          "fluid.grid.lower=[-0.25 cm, -0.25 cm, 0]",
          "fluid.grid.upper=[0.25 cm, 0.25 cm, 2 cm]",
          "fluid.effects.0.rigid_wall.centerline=straight",
          "fluid.effects.0.rigid_wall.length=2 cm",
          "fluid.viscosity=1 P",
          "time.end=0.03 s",
          "time.fluid_dt=1 ms",
          "output.series_every=0.03 s"};
}

TEST(IbLumen, UreterOnTheReducedDomainAroundItsWallIsTheWholeBoxs) {
  const FluidRun reduced =
      run_fluid("configs/ch4_fluid_domain.yaml", straight_ureter(), "ureter_reduced", 2);
  ASSERT_EQ(reduced.status, 0) << reduced.log;
  auto whole_keys = straight_ureter();
  whole_keys.push_back(
      "fluid.grid.blocks={size: [8, 8, 8], inside: {lower: [-1, -1, -1], upper: [1, 1, 3]}}");
  const FluidRun whole = run_fluid("configs/ch4_fluid_domain.yaml", whole_keys, "ureter_whole", 2);
  ASSERT_EQ(whole.status, 0) << whole.log;
  const double kept = reduced.summary["resolution"]["fluid_cells"].as<double>();
  const double box = reduced.summary["resolution"]["fluid_box_cells"].as<double>();
  const double q = reduced.result("lumen_flow_rate_middle");
  const double q_whole = whole.result("lumen_flow_rate_middle");
  std::printf(
      "straight ureter: %.0f of %.0f cells kept, Q %.6g reduced, %.6g whole, range "
      "%.4g..%.4g\n",
      kept, box, q, q_whole, reduced.result("lumen_flow_rate_min"),
      reduced.result("lumen_flow_rate_max"));
  // Only the blocks the kernels reach are kept (62% here: the box is narrow; 8.6% at Domain 1).
  EXPECT_LT(kept, 0.7 * box);
  // The removed blocks' free-slip faces lie 3 cells beyond the points, where the fluid moves
  // only with the wall's residual slip (no drag here): the cut changes the lumen's flow by 1.1%
  // (measured), below the IB's own error at this resolution (next).
  EXPECT_NEAR(q / q_whole, 1.0, 0.02);
  // Poiseuille in the star's section, by a finite-difference solve of mu Lap w = -G on 400^2
  // and 800^2 cells (0.0073926, 0.0073157 cm3/s; extrapolated 0.00729): measured 0.00653,
  // 10.5% low (the section is 6 cells across its folds, 13 across its tips).
  EXPECT_NEAR(q / 0.00729, 1.0, 0.15);
  // The wall holds the lumen's pressure: the flux along it varies by 5% (measured; the same
  // lumen with the solid scenes' depth 0.4 loses 5x of it along 2 cm, its folds unresolved).
  EXPECT_GT(q, 0.0);
  EXPECT_LT((reduced.result("lumen_flow_rate_max") - reduced.result("lumen_flow_rate_min")) / q,
            0.1);
  // No urine moving backwards in the lumen's core (the cells beyond the kernels' reach of the
  // wall, which must be there to count: 0.0137 of the lumen's 0.039 cm3; measured 0 backward).
  EXPECT_GT(reduced.result("lumen_core_volume"), 0.2 * reduced.result("lumen_volume"));
  EXPECT_EQ(reduced.result("lumen_reflux_volume"), 0.0);
}

// The drag on the fluid outside the lumen (from the wall on, as ch4_fluid_domain.yaml has it):
// the flux along the lumen is one value (measured 1.7%).
TEST(IbLumen, UreterWithTheOutsideDragKeepsOneFluxAlongIt) {
  const FluidRun r =
      run_fluid("configs/ch4_fluid_domain.yaml", straight_ureter(true), "ureter_drag", 2);
  ASSERT_EQ(r.status, 0) << r.log;
  const double q = r.result("lumen_flow_rate_middle");
  std::printf("straight ureter, outside drag: Q %.6g, range %.4g..%.4g\n", q,
              r.result("lumen_flow_rate_min"), r.result("lumen_flow_rate_max"));
  EXPECT_GT(q, 0.0);
  EXPECT_LT((r.result("lumen_flow_rate_max") - r.result("lumen_flow_rate_min")) / q, 0.03);
}

}  // namespace
}  // namespace urosim::testing
