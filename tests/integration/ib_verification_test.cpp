// The immersed boundary's verification scenes (issue 5's tests 1-3), run by the fluid
// executable as a user would, against the exact or published values their diagnostics compute
// from the scene's own parameters (fluid/ib_verification.hpp). Every scene keeps the global
// retraction (fluid/effects/wall.hpp): no per-case offsets.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/error.hpp"
#include "integration/fluid_run.hpp"

namespace urosim::testing {
namespace {

// A rigid pipe or duct scene at n cells across the diameter (side): cubic cells h = 1 / n cm,
// the box 5 cells beyond the wall each side and 4 cells long (periodic).
FluidRun run_across(const std::string& scene, int n, const std::string& name) {
  const int m = n + 10;
  const double half = 0.5 * m / n;
  return run_fluid(scene,
                   {cat("fluid.grid.cells=[", m, ", ", m, ", 4]"),
                    cat("fluid.grid.lower=[", -half, " cm, ", -half, " cm, 0]"),
                    cat("fluid.grid.upper=[", half, " cm, ", half, " cm, ", 4.0 / n, " cm]")},
                   cat(name, "_", n));
}

// Test 1: the flow rate of the lumen against its exact value at n and 2n cells across: within
// `bound` at 2n (measured at 32: 0.13% for the pipe, 0.10% for the duct; at 64: 0.019% for the
// pipe), falling at order >= 1 (measured 3.2 for the pipe from 16: the retraction cancels the
// first-order wall shift, 0.40 h with none, and leaves the second-order rest), and the points'
// velocity after the step below 1e-3 of the mean (9.4e-4 and 7.1e-4 at 32: the floor that
// points denser than the kernel resolves leave).
void check_lumen_flow(const std::string& scene, const std::string& name, int n, double bound) {
  const FluidRun coarse = run_across(scene, n, name), fine = run_across(scene, 2 * n, name);
  ASSERT_EQ(coarse.status, 0) << coarse.log;
  ASSERT_EQ(fine.status, 0) << fine.log;
  const double e1 = coarse.result("flow_rate_relative_error");
  const double e2 = fine.result("flow_rate_relative_error");
  const double order = std::log2(e1 / e2);
  std::printf("%s: flow-rate error %.4g at %d cells, %.4g at %d, order %.2f\n", name.c_str(), e1, n,
              e2, 2 * n, order);
  EXPECT_LT(e2, bound);
  EXPECT_GE(order, 1.0);
  EXPECT_LT(fine.result("wall_slip"), 1e-3);
  EXPECT_EQ(fine.summary["immersed_boundary"]["steps_at_cap"].as<long>(), 0);
  // The mean wall shear stress from the points' traction against the lumen's force balance:
  // within 15% (measured 8.9% for the pipe, 9.2% for the duct at 32 cells, from the felt forces:
  // the kernel spreads part of the wall's force beyond it, where the box walls take it, so the
  // points carry 8.5% more than the lumen's body force).
  std::printf("%s: mean wall shear stress error %.3g at %d cells\n", name.c_str(),
              fine.result("wall_shear_stress_relative_error"), 2 * n);
  EXPECT_LT(fine.result("wall_shear_stress_relative_error"), 0.15);
}

TEST(IbVerification, RigidPipeFlowRateMatchesHagenPoiseuille) {
  check_lumen_flow("configs/ib_pipe_poiseuille.yaml", "ib_pipe", 16, 0.08);
}

TEST(IbVerification, RigidDuctFlowRateMatchesTheSeries) {
  check_lumen_flow("configs/ib_duct.yaml", "ib_duct", 16, 0.08);
}

// The wall's shear stress is read from the forces as the fluid feels them (felt_forces): the
// raw point forces carry a part the kernel does not pass to the fluid, which grows as 1 / dt
// (the mean read from them was 0.28 at dt 10 ms and 22 at 0.1 ms). The pipe at 16 cells across,
// steady, at dt 10 ms and 1 ms: the same mean shear stress within 5% (measured 0.2834 and
// 0.2829), both within 15% of G R / 2.
TEST(IbVerification, WallShearStressDoesNotDependOnTheStep) {
  const auto run = [](const char* dt, const char* end, const char* name) {
    return run_fluid(
        "configs/ib_pipe_poiseuille.yaml",
        {"fluid.grid.cells=[26, 26, 4]", "fluid.grid.lower=[-0.8125 cm, -0.8125 cm, 0]",
         "fluid.grid.upper=[0.8125 cm, 0.8125 cm, 0.25 cm]", cat("time.fluid_dt=", dt),
         cat("time.end=", end)},
        name);
  };
  const FluidRun coarse = run("10 ms", "1 s", "ib_pipe_wss_10ms");
  const FluidRun fine = run("1 ms", "0.6 s", "ib_pipe_wss_1ms");
  ASSERT_EQ(coarse.status, 0) << coarse.log;
  ASSERT_EQ(fine.status, 0) << fine.log;
  const double a = coarse.result("mean_wall_shear_stress"),
               b = fine.result("mean_wall_shear_stress");
  std::printf("ib_pipe mean wall shear stress: %.4g at dt 10 ms, %.4g at 1 ms (G R / 2 = 0.25)\n",
              a, b);
  EXPECT_NEAR(b / a, 1.0, 0.05);
  EXPECT_NEAR(a / 0.25, 1.0, 0.15);
  EXPECT_NEAR(b / 0.25, 1.0, 0.15);
}

// The IB with the explicit viscous step (the thesis's, AB2): the pipe at 16 cells across, to
// 0.5 s (the slowest mode decays as e^-23t) at the step's viscous limit (about 3000 steps),
// within 8% of Hagen-Poiseuille (measured 0.19% at 1 s, as Crank-Nicolson at the same step; the
// scene's 10 ms steps give 1.26%: the rigid wall's flow depends on the step, README).
TEST(IbVerification, RigidPipeByTheExplicitViscousStep) {
  const FluidRun r =
      run_fluid("configs/ib_pipe_poiseuille.yaml",
                {"fluid.grid.cells=[26, 26, 4]", "fluid.grid.lower=[-0.8125 cm, -0.8125 cm, 0]",
                 "fluid.grid.upper=[0.8125 cm, 0.8125 cm, 0.25 cm]", "fluid.viscous=explicit",
                 "time.fluid_dt=auto", "time.end=0.5 s"},
                "ib_pipe_explicit");
  ASSERT_EQ(r.status, 0) << r.log;
  std::printf("ib_pipe, explicit viscous step: flow-rate error %.4g, slip %.3g, %ld steps\n",
              r.result("flow_rate_relative_error"), r.result("wall_slip"),
              r.summary["steps"]["fluid"].as<long>());
  EXPECT_LT(r.result("flow_rate_relative_error"), 0.08);
  EXPECT_LT(r.result("wall_slip"), 1e-3);
}

// Test 2 with the explicit viscous step (long: about 900 steps of the viscous limit): c_D within
// 6% of 5.5795 at D/h = 16 (measured 5.645, 1.2%; Crank-Nicolson 5.596).
TEST(LongIbVerification, SchaferTurekByTheExplicitViscousStep) {
  const FluidRun r =
      run_fluid("configs/ib_cylinder_turek.yaml", {"fluid.viscous=explicit"}, "ib_turek_explicit");
  ASSERT_EQ(r.status, 0) << r.log;
  std::printf("Schafer-Turek, explicit viscous step: c_D %.5g\n", r.result("drag_coefficient"));
  EXPECT_NEAR(r.result("drag_coefficient") / 5.5795, 1.0, 0.06);
}

// The half distribution (each point spreads to its wall's side only, retraction 0): the pipe at
// 32 cells across within 3% of Hagen-Poiseuille (measured 1.25%; 0.67% at 16, 0.83% at 64: the
// forcing loop converges less far, 5 steps at its cap, and leaves about 1%), the slip below
// 2e-3 of the mean (1.3e-3). HD's one-sided force holds the wall less tightly than FD's at this
// low Reynolds number, which is why the thesis (and our default) takes FD.
TEST(IbVerification, RigidPipeByHalfDistribution) {
  const int n = 32, m = n + 10;
  const double half = 0.5 * m / n;
  const FluidRun r =
      run_fluid("configs/ib_pipe_poiseuille.yaml",
                {cat("fluid.grid.cells=[", m, ", ", m, ", 4]"),
                 cat("fluid.grid.lower=[", -half, " cm, ", -half, " cm, 0]"),
                 cat("fluid.grid.upper=[", half, " cm, ", half, " cm, ", 4.0 / n, " cm]"),
                 "fluid.immersed_boundary.distribution=half"},
                "ib_pipe_half");
  ASSERT_EQ(r.status, 0) << r.log;
  std::printf("ib_pipe, half distribution: flow-rate error %.4g, slip %.3g at %d cells\n",
              r.result("flow_rate_relative_error"), r.result("wall_slip"), n);
  EXPECT_EQ(r.summary["immersed_boundary"]["distribution"].as<std::string>(), "half");
  EXPECT_DOUBLE_EQ(r.summary["immersed_boundary"]["retraction"].as<double>(), 0.0);
  EXPECT_LT(r.result("flow_rate_relative_error"), 0.03);
  EXPECT_LT(r.result("wall_slip"), 2e-3);
}

// Test 1, long: within 3% at 64 cells across, the order from 32.
TEST(LongIbVerification, RigidPipeAt64Cells) {
  check_lumen_flow("configs/ib_pipe_poiseuille.yaml", "ib_pipe", 32, 0.03);
}

TEST(LongIbVerification, RigidDuctAt64Cells) {
  check_lumen_flow("configs/ib_duct.yaml", "ib_duct", 32, 0.03);
}

// Test 2: Schäfer & Turek 2D-1 (Re 20) at D/h = 16: the drag coefficient within 6% of 5.5795
// (measured 5.595, 0.28%); the front-back pressure difference and the lift are printed (0.1155
// against 0.1175, and 0.0134 against 0.0106: the lift, a hundredth of the drag, is the
// asymmetry of a staircase cylinder at 16 cells). 4 s of the scene's 6: the drag has settled
// (5.5951 at 4 s, 5.5960 at 6 s, measured).
TEST(IbVerification, SchaferTurekDragAtSixteenCellsAcross) {
  const FluidRun r = run_fluid("configs/ib_cylinder_turek.yaml", {"time.end=4 s"}, "ib_turek_16");
  ASSERT_EQ(r.status, 0) << r.log;
  std::printf("Schafer-Turek D/h 16: c_D %.4f (error %.3g), dp %.4f (error %.3g), c_L %.4f\n",
              r.result("drag_coefficient"), r.result("drag_coefficient_relative_error"),
              r.result("pressure_difference"), r.result("pressure_difference_relative_error"),
              r.result("lift_coefficient"));
  EXPECT_NEAR(r.result("reynolds_number"), 20, 0.01);
  EXPECT_LT(r.result("drag_coefficient_relative_error"), 0.06);
  // The loop converges in every step but the impulsive start's first few (4 of 425 measured).
  EXPECT_LE(r.summary["immersed_boundary"]["steps_at_cap"].as<long>(), 10);
}

// Test 2, long: D/h = 32: the drag within 3%, the pressure difference within 5% of 0.1175.
TEST(LongIbVerification, SchaferTurekAtThirtyTwoCellsAcross) {
  const FluidRun r = run_fluid(
      "configs/ib_cylinder_turek.yaml",
      {"fluid.grid.cells=[704, 132, 2]", "fluid.grid.upper=[2.2 cm, 0.41 cm, 0.00625 cm]"},
      "ib_turek_32");
  ASSERT_EQ(r.status, 0) << r.log;
  std::printf("Schafer-Turek D/h 32: c_D %.4f (error %.3g), dp %.4f (error %.3g), c_L %.4f\n",
              r.result("drag_coefficient"), r.result("drag_coefficient_relative_error"),
              r.result("pressure_difference"), r.result("pressure_difference_relative_error"),
              r.result("lift_coefficient"));
  EXPECT_LT(r.result("drag_coefficient_relative_error"), 0.03);
  EXPECT_LT(r.result("pressure_difference_relative_error"), 0.05);
}

// Test 3: kinematic peristalsis in the plane channel (lambda / a = 20, Re 0.1, 6 cells across a,
// 2h along the wave, 100 steps a period): the free-pumping mean flow over 2 a c within 10% of
// 3 phi^2 / (2 + phi^2) (measured -8.1%, -6.2%, -2.9% for phi 0.2, 0.4, 0.6; -7.9%, -5.8%, -2.0%
// with h along the wave; at 12 cells across a (h along) and 200 steps a
// period phi 0.4 is -1.6%: the error is the moving wall's, first order in the step).
void check_free_pumping(double phi, const std::string& dt) {
  const FluidRun r = run_fluid(
      "configs/peristaltic_channel.yaml",
      {cat("fluid.effects.0.prescribed_wall.amplitude_ratio=", phi), "time.fluid_dt=" + dt},
      cat("peristaltic_channel_", phi));
  ASSERT_EQ(r.status, 0) << r.log;
  std::printf("peristaltic channel phi %.1f: mean flow %.4f, theory %.4f (error %.3g)\n", phi,
              r.result("mean_flow_normalised"), r.result("mean_flow_theory"),
              r.result("mean_flow_relative_error"));
  EXPECT_NEAR(r.result("mean_flow_theory"), 3 * phi * phi / (2 + phi * phi), 1e-12);
  EXPECT_LT(r.result("mean_flow_relative_error"), 0.10);
  EXPECT_EQ(r.summary["immersed_boundary"]["steps_at_cap"].as<long>(), 0);
}

TEST(IbVerification, PeristalticChannelFreePumpingPhi02) {
  check_free_pumping(0.2, "20 ms");
}
TEST(IbVerification, PeristalticChannelFreePumpingPhi04) {
  check_free_pumping(0.4, "20 ms");
}
// The throat's flow is faster at phi 0.6: 12.5 ms keeps the Courant number below 1.
TEST(IbVerification, PeristalticChannelFreePumpingPhi06) {
  check_free_pumping(0.6, "12.5 ms");
}

// Test 6: a nearly closed lumen, phi 0.9 (the throat 0.1 a = 0.6 h wide, so the two walls'
// points share cells): both forcing methods stay stable, say how each step ended (converged, at
// the cap, or stalled at the slip floor), and keep the slip and the forces bounded (measured
// over 0.5 s with h along the wave: slip 1.4% of the speed, wall force 0.009 dyn, velocity 1.4 c
// at the throat; over the test's 0.1 s at the scene's 2h: slip 2.4%). The multi-direct loop
// removes a moving wall's normal slip slowly (why the conjugate gradient is the default there):
// its slip stays below the flow's speed (0.42 measured), not at 1%.
void check_nearly_closed(const std::string& method, double slip_bound, bool reaches_cap) {
  const FluidRun r =
      run_fluid("configs/peristaltic_channel.yaml",
                {"fluid.effects.0.prescribed_wall.amplitude_ratio=0.9", "time.fluid_dt=5 ms",
                 "time.end=0.1 s", "diagnostics=[]", "fluid.immersed_boundary.method=" + method},
                "ib_nearly_closed_" + method);
  ASSERT_EQ(r.status, 0) << r.log;
  const YAML::Node ib = r.summary["immersed_boundary"];
  const long ended = ib["steps_at_cap"].as<long>() + ib["steps_stalled"].as<long>();
  std::printf("nearly closed (%s): %ld of %ld steps short of the tolerance, slip %.3g\n",
              method.c_str(), ended, r.summary["steps"]["fluid"].as<long>(),
              ib["slip_max"].as<double>());
  // The CG ends every step at the slip floor before its cap (20 of 20 stalled, measured); the
  // loop, slower on a moving wall, ends every one at the cap.
  EXPECT_EQ(ib["steps_at_cap"].as<long>() > 0, reaches_cap);
  EXPECT_EQ(ended, r.summary["steps"]["fluid"].as<long>());
  EXPECT_LT(ib["slip_max"].as<double>(), slip_bound);
  EXPECT_LT(r.result("max_velocity"), 5.0);  // cm/s: 5 c
  for (const char* f : {"wall_force_x", "wall_force_y", "wall_force_z"})
    EXPECT_LT(std::abs(r.result(f)), 1.0) << f;  // dyn
}

TEST(IbVerification, NearlyClosedLumenStaysStableByConjugateGradient) {
  check_nearly_closed("conjugate_gradient", 0.05, false);
}
TEST(IbVerification, NearlyClosedLumenStaysStableByMultiDirect) {
  check_nearly_closed("multi_direct", 1.0, true);
}

// Test 3, long: the axisymmetric tube (phi 0.4) on 2 ranks, within 10% of the theory at free
// pumping and within 0.05 pi a^2 c of it at the adverse rise that halves the free flow,
//   dP = (Theta_0 / 2) 8 mu lambda c J_4 / a^2   (validation.md).
// Measured: free 0.5507 against 0.5110 (+7.8%), adverse (933 Ba) 0.2840 against 0.2555
// (+0.029), 16 min a run.
TEST(LongIbVerification, PeristalticTubeAgainstShapiro) {
  const double phi = 0.4, a = 0.1, lambda = 2, c = 1, mu = 1, p2 = phi * phi;
  const double j4 = (2 + 3 * p2) / (2 * std::pow(1 - p2, 3.5));
  const double free_flow = p2 * (16 - p2) / (2 * (2 + 3 * p2));
  const double rise = free_flow / 2 * 8 * mu * lambda * c * j4 / (a * a);
  const FluidRun free = run_fluid("configs/peristaltic_pump.yaml", {}, "peristaltic_tube_free", 2);
  ASSERT_EQ(free.status, 0) << free.log;
  const FluidRun adverse = run_fluid("configs/peristaltic_pump.yaml",
                                     {cat("fluid.effects.0.prescribed_wall.pressure_rise=", rise)},
                                     "peristaltic_tube_adverse", 2);
  ASSERT_EQ(adverse.status, 0) << adverse.log;
  std::printf("peristaltic tube: free %.4f (theory %.4f), adverse dP %.4g Ba: %.4f (theory %.4f)\n",
              free.result("mean_flow_normalised"), free.result("mean_flow_theory"), rise,
              adverse.result("mean_flow_normalised"), adverse.result("mean_flow_theory"));
  EXPECT_NEAR(free.result("mean_flow_theory"), free_flow, 1e-12);
  EXPECT_NEAR(adverse.result("mean_flow_theory"), free_flow / 2, 1e-12);
  EXPECT_LT(free.result("mean_flow_relative_error"), 0.10);
  EXPECT_LT(std::abs(adverse.result("mean_flow_error")), 0.05);
}

}  // namespace
}  // namespace urosim::testing
