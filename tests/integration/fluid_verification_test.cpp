// The fluid solver against exact and published solutions (issue 4, tests 1-5; formulas in
// validation.md, computed by fluid/verification.cpp from each scene's own parameters).
#include <cmath>
#include <fstream>

#include "common/error.hpp"
#include "fluid_run.hpp"

namespace urosim::testing {
namespace {

// Test 5 in every run: after each projection max |div u| dx / U stays below 1e-10 (the
// pressure tolerance of these scenes is 1e-10 or tighter; at 1e-8 the cavity reaches 2e-9).
void expect_divergence_free(const FluidRun& r) {
  EXPECT_LT(r.result("max_divergence_scaled"), 1e-10) << r.out;
}

// Test 1: h and dt halved together (Courant number fixed), three resolutions; the error at t = 1 s
// falls by four each time when the method is second order in space and in time.
TEST(FluidVerification, TaylorGreenIsSecondOrderInSpaceAndTime) {
  std::vector<double> errors;
  for (int n : {16, 32, 64}) {
    const auto r = run_fluid(
        "configs/taylor_green.yaml",
        {cat("fluid.grid.cells=[", n, ",", n, ",2]"), cat("time.fluid_dt=", 0.1 * 16 / n)},
        cat("fluid_tg_", n));
    ASSERT_EQ(r.status, 0) << r.log;
    errors.push_back(r.result("velocity_relative_error"));
    expect_divergence_free(r);
  }
  for (std::size_t i = 0; i + 1 < errors.size(); ++i) {
    const double order = std::log2(errors[i] / errors[i + 1]);
    EXPECT_GE(order, 1.9) << "between levels " << i << " and " << i + 1;
  }
}

// Test 2: plane Poiseuille from rest to steady state. The ghost-reflection wall gives the exact
// parabola plus G h^2 / (8 mu) (fluid/boundary_conditions.hpp), a relative error (h / H)^2: the
// measured error must be that to 1%, at 8, 16 and 32 cells across (so order 2 exactly).
TEST(FluidVerification, PoiseuilleErrorIsTheWallTreatmentsSecondOrder) {
  std::vector<double> errors;
  for (int n : {8, 16, 32}) {
    const auto r = run_fluid("configs/poiseuille_channel.yaml",
                             {cat("fluid.grid.cells=[4,", n, ",2]")}, cat("fluid_poiseuille_", n));
    ASSERT_EQ(r.status, 0) << r.log;
    EXPECT_TRUE(r.summary["results"]["steady"].as<bool>()) << n;
    const double predicted = r.result("predicted_relative_error");
    EXPECT_NEAR(r.result("velocity_relative_error") / predicted, 1.0, 0.01) << n << " cells";
    errors.push_back(r.result("velocity_relative_error"));
    expect_divergence_free(r);
  }
  for (std::size_t i = 0; i + 1 < errors.size(); ++i)
    EXPECT_NEAR(std::log2(errors[i] / errors[i + 1]), 2.0, 0.02);
}

// Test 2: the steady Stokes-like solution is exactly linear in 1 / viscosity (the convective term
// vanishes for a parallel flow), so doubling mu halves every velocity to the steady tolerance.
TEST(FluidVerification, PoiseuilleVelocityScalesAsOneOverViscosity) {
  const auto a =
      run_fluid("configs/poiseuille_channel.yaml", {"fluid.viscosity=1 P"}, "fluid_poiseuille_mu1");
  const auto b =
      run_fluid("configs/poiseuille_channel.yaml", {"fluid.viscosity=2 P"}, "fluid_poiseuille_mu2");
  ASSERT_EQ(a.status, 0) << a.log;
  ASSERT_EQ(b.status, 0) << b.log;
  EXPECT_NEAR(b.result("max_velocity") * 2 / a.result("max_velocity"), 1.0, 1e-9);
  EXPECT_NEAR(b.result("flow_rate_outlet") * 2 / a.result("flow_rate_outlet"), 1.0, 1e-9);
  // And the exact solution it is compared with scales too: the relative errors agree.
  EXPECT_NEAR(a.result("velocity_relative_error"), b.result("velocity_relative_error"), 1e-9);
}

// Test 3: square duct, 32 x 32 cells across: the flow rate within 0.5% of the series solution.
TEST(FluidVerification, SquareDuctFlowRate) {
  const auto r = run_fluid("configs/duct.yaml", {}, "fluid_duct");
  ASSERT_EQ(r.status, 0) << r.log;
  EXPECT_TRUE(r.summary["results"]["steady"].as<bool>());
  EXPECT_LT(r.result("flow_rate_relative_error"), 0.005);
  expect_divergence_free(r);
}

// Test 4: the lid-driven cavity at Re 100 (64 x 64, steady): both centre-line profiles within
// 2% of the lid speed of Ghia, Ghia & Shin's tables.
TEST(FluidVerification, CavityMatchesGhia) {
  const auto r = run_fluid("configs/cavity.yaml", {}, "fluid_cavity");
  ASSERT_EQ(r.status, 0) << r.log;
  EXPECT_NEAR(r.result("reynolds"), 100, 1e-9);
  EXPECT_TRUE(r.summary["results"]["steady"].as<bool>());
  EXPECT_LT(r.result("ghia_u_max_error"), 0.02);
  EXPECT_LT(r.result("ghia_v_max_error"), 0.02);
  expect_divergence_free(r);
}

}  // namespace
}  // namespace urosim::testing

namespace urosim::testing {
namespace {

// A run that blows up (here: the velocity passes a bound set low on purpose) stops with the
// step, the face and the quantity named, status 3, summary failed, and fields.xdmf holding the
// last good step, not the bad one.
TEST(FluidVerification, ABlowUpStopsAndNamesWhereAndKeepsTheLastGoodFields) {
  const auto r =
      run_fluid("configs/cavity.yaml",
                {"fluid.velocity_bound=0.5 cm/s", "fluid.grid.cells=[16,16,2]"}, "fluid_blow_up");
  EXPECT_EQ(r.status, 3) << r.log;
  EXPECT_EQ(r.summary["status"].as<std::string>(), "failed");
  const std::string error = r.summary["error"].as<std::string>();
  EXPECT_NE(error.find("blew up at step"), std::string::npos) << error;
  EXPECT_NE(error.find("u_x = "), std::string::npos) << error;
  EXPECT_NE(error.find("at face ("), std::string::npos) << error;
  std::ifstream xdmf(r.out / "fields.xdmf");
  const std::string text((std::istreambuf_iterator<char>(xdmf)), {});
  const auto at = text.rfind("Time Value=\"");
  ASSERT_NE(at, std::string::npos);
  const double last = std::stod(text.substr(at + 12));
  const auto t = error.find("(t = ");
  ASSERT_NE(t, std::string::npos);
  EXPECT_LT(last, std::stod(error.substr(t + 5)));
}

}  // namespace
}  // namespace urosim::testing
