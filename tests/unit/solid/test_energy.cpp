// The energy balance of the central-difference integrator (SolidState::internal_work,
// external_work, damping_work): with midpoint-velocity work increments the update balances
// exactly, KE(n + 1/2) - KE(n - 1/2) = dW_int + dW_ext - dW_damp per step and dof, so the only
// imbalance is round-off. Bound: each step adds a few ulp of its largest term (|dW| <= |W|), so
// after N steps |imbalance| <= ~N x 1e-16 x |W|: 1e-10 of the work for the runs here (N <= 3000),
// with a margin of about 100 for the reduction order. A scheme off by one half step (work with
// v_new instead of v_mid) misses by the kinetic energy's own order, about 1e-3 to 1e-1.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "solid/effects/registry.hpp"
#include "solid/solid_solver.hpp"
#include "solid/wall_diagnostics.hpp"
#include "unit/solid/linear_wall.hpp"

namespace urosim::solid {
namespace {

TetMesh small_tube() {
  TubeSpec t;
  t.length = 1.0;
  t.around = 12;
  t.through = 2;
  t.along = 6;
  return generate_tube(t);
}

std::vector<std::unique_ptr<SolidEffect>> effects(const SolidModel& model,
                                                  const std::vector<std::string>& yaml) {
  std::vector<std::unique_ptr<SolidEffect>> out;
  for (std::size_t i = 0; i < yaml.size(); ++i) {
    const Node item(YAML::Load(yaml[i]), "solid.effects." + std::to_string(i));
    auto [name, node] = item.single_entry();
    out.push_back(make_solid_effect(name, node, model));
  }
  return out;
}

void print(const char* what, const EnergyBalance& e) {
  std::printf(
      "%s: KE %.6e, W_int %.6e, W_ext %.6e, W_damp %.6e, injected %.6e erg; imbalance %.3e\n", what,
      e.kinetic, e.internal_work, e.external_work, e.damping_work, e.injected,
      e.imbalance_relative);
}

// A clamped tube struck by a ramped external follower pressure, with the wall's material damping
// and a mass-proportional damping: the pressure does positive work, the wall stores and
// dissipates (W_int < 0), the mass damping removes energy.
TEST(SolidEnergy, BalanceClosesToRoundOffWithBothDampings) {
  omp_set_num_threads(1);
  const SolidModel model(small_tube(), linear_wall(0.5));
  SolidSolver solver(
      model,
      effects(model, {"fixed_nodes: {sets: [end_lo]}",
                      "external_pressure: {sets: [outer], pressure: 2000 Ba, ramp: 1 ms}"}),
      0.9 * model.stable_time_step(200.0));
  solver.set_mass_damping(200.0);
  double worst = 0;
  for (int k = 0; k < 3000; ++k) {
    solver.step();
    worst = std::max(worst, energy_balance(solver).imbalance_relative);
  }
  const EnergyBalance e = energy_balance(solver);
  print("pressure, material + mass damping", e);
  EXPECT_GT(e.external_work, 0);
  EXPECT_LT(e.internal_work, 0);
  EXPECT_GT(e.damping_work, 0);
  EXPECT_GT(e.kinetic, 0);
  EXPECT_LT(worst, 1e-10);
  // The balance is not trivially satisfied: every term is a sizeable part of the work.
  EXPECT_GT(e.damping_work, 1e-3 * e.external_work);
  EXPECT_GT(-e.internal_work, 0.1 * e.external_work);
}

// Free vibration from a set velocity field: the kinetic energy set is counted as injected, and
// material damping alone takes it out through W_int.
TEST(SolidEnergy, InjectedKineticEnergyIsCounted) {
  omp_set_num_threads(1);
  const SolidModel model(small_tube(), linear_wall(0.2));
  SolidSolver solver(model, {}, 0.9 * model.stable_time_step());
  std::vector<double> v(model.mesh().x.size());
  for (int i = 0; i < model.num_nodes(); ++i) {
    const double* X = &model.mesh().x[3 * i];
    const double r = std::hypot(X[0], X[1]);
    v[3 * i] = 0.01 * X[0] / r;
    v[3 * i + 1] = 0.01 * X[1] / r;
  }
  solver.set_velocities(v);
  EXPECT_GT(solver.state().injected_kinetic_energy, 0);
  EXPECT_LT(energy_balance(solver).imbalance_relative, 1e-15);
  for (int k = 0; k < 2000; ++k)
    solver.step();
  const EnergyBalance e = energy_balance(solver);
  print("free vibration, material damping", e);
  EXPECT_EQ(e.external_work, 0);
  EXPECT_LT(e.internal_work, 0);
  EXPECT_LT(e.imbalance_relative, 1e-10);
}

// Dynamic relaxation changes the mass damping every 20 steps and the step with the modulus in
// use: every step is still a central-difference step, and the balance still closes.
TEST(SolidEnergy, BalanceClosesUnderDynamicRelaxation) {
  omp_set_num_threads(1);
  const SolidModel model(small_tube(), linear_wall(0.0));
  SolidSolver solver(model,
                     effects(model, {"fixed_nodes: {sets: [end_lo, end_hi]}",
                                     "external_pressure: {sets: [outer], pressure: 1000 Ba}"}),
                     0.9 * model.stable_time_step());
  RelaxationOptions o;
  o.ramp = 1e-3;
  o.max_steps = 3000;
  relax(solver, o, {});
  const EnergyBalance e = energy_balance(solver);
  print("dynamic relaxation", e);
  EXPECT_GT(e.damping_work, 0);
  EXPECT_LT(e.imbalance_relative, 1e-10);
}

}  // namespace
}  // namespace urosim::solid
