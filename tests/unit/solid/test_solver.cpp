// The explicit integrator (Eq 2.47) and dynamic relaxation: acceptance test 5 of issue 2 (energy
// conservation of undamped small-amplitude vibration; dynamic relaxation against a long damped
// run), thread-count determinism, and exact save/restore of the state.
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
  t.length = 2.0;
  t.around = 12;
  t.through = 2;
  t.along = 10;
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

/// The small-strain energy 1/2 eps : C : eps that Eq 2.45 linearises to (2G dev eps + K tr eps),
/// evaluated independently of the solver's kernels.
double strain_energy(const SolidModel& model, std::span<const double> x) {
  const double G = model.material().shear_modulus, nu = model.material().poisson;
  const double K = 2 * G * (1 + nu) / (3 * (1 - 2 * nu));
  double w = 0;
  const auto& m = model.mesh();
  for (const auto& t : m.tets) {
    Mat3 dX, dx;
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) {
        dX(c, a) = m.x[3 * t[a + 1] + c] - m.x[3 * t[0] + c];
        dx(c, a) = x[3 * t[a + 1] + c] - x[3 * t[0] + c];
      }
    const Mat3 H = dx * dX.inverse() - Mat3::Identity();
    const Mat3 eps = 0.5 * (H + H.transpose());
    const double tr = eps.trace();
    const Mat3 dev = eps - tr / 3 * Mat3::Identity();
    w += dX.determinant() / 6 * (G * (dev.array() * dev.array()).sum() + 0.5 * K * tr * tr);
  }
  return w;
}

// Undamped free vibration of a free tube started in a breathing velocity field with strain
// amplitude ~1e-5 (geometric and material nonlinearity ~1e-5): central difference conserves
// 1/2 v(-) M v(+) + W(x) for a linear system, so kinetic plus strain energy must stay within 0.5%
// (the bound) over 10^4 steps.
TEST(SolidSolverEnergy, UndampedVibrationConservesEnergy) {
  omp_set_num_threads(1);  // a small mesh: threads would only add barrier cost
  const SolidModel model(small_tube(), linear_wall(0.0));
  SolidSolver solver(model, {}, 0.9 * model.stable_time_step());
  std::vector<double> v(model.mesh().x.size());
  for (int i = 0; i < model.num_nodes(); ++i) {
    const double* X = &model.mesh().x[3 * i];
    const double r = std::hypot(X[0], X[1]);
    v[3 * i] = 0.01 * X[0] / r;
    v[3 * i + 1] = 0.01 * X[1] / r;
  }
  solver.set_velocities(v);
  const auto mass = model.mass();
  double e0 = -1, worst = 0;
  for (int k = 0; k < 10000; ++k) {
    const bool sample = k % 10 == 0;
    std::vector<double> x_n, v_minus;
    if (sample) {
      x_n = solver.state().x;
      v_minus = solver.state().v;
    }
    solver.step();
    if (!sample) continue;
    double ke = 0;
    for (std::size_t i = 0; i < v_minus.size(); ++i)
      ke += 0.5 * mass[i / 3] * v_minus[i] * solver.state().v[i];
    const double e = ke + strain_energy(model, x_n);
    if (e0 < 0) e0 = e;
    worst = std::max(worst, std::abs(e / e0 - 1));
  }
  std::printf("energy drift over 10^4 steps: max %.3e of E0 = %.3e erg\n", worst, e0);
  EXPECT_LT(worst, 0.005);
}

// Dynamic relaxation (artificial mass damping, estimated) and a long run with the wall's own
// damping (Eq 2.45's viscous term) must reach the same equilibrium: within 0.1% (the issue's
// bound) in the mid-length outer radial displacement of the clamped tube under 1000 Ba.
TEST(SolidSolverRelaxation, AgreesWithLongDampedRun) {
  omp_set_num_threads(1);
  const std::vector<std::string> loads = {"fixed_nodes: {sets: [end_lo, end_hi]}",
                                          "external_pressure: {sets: [outer], pressure: 1000 Ba}"};
  const SolidModel relaxed_model(small_tube(), linear_wall(0.0));
  SolidSolver dr(relaxed_model, effects(relaxed_model, loads),
                 0.9 * relaxed_model.stable_time_step());
  RelaxationOptions o;
  o.ramp = 2e-3;
  const RelaxationResult r = relax(dr, o, {});
  ASSERT_TRUE(r.converged);
  const double u_dr = outer_radial_displacement_mid(relaxed_model.mesh(), dr.state().x).mean;

  // 3 P: the breathing mode (~1000 rad/s) then decays in ~0.03 s; run 0.4 s.
  const SolidModel damped_model(small_tube(), linear_wall(3.0));
  SolidSolver damped(damped_model, effects(damped_model, loads),
                     0.9 * damped_model.stable_time_step());
  const long steps = static_cast<long>(0.4 / damped.dt());
  for (long k = 0; k < steps; ++k)
    damped.step();
  const double u_long = outer_radial_displacement_mid(damped_model.mesh(), damped.state().x).mean;
  std::printf("dynamic relaxation %.8e cm in %ld steps; damped run %.8e cm in %ld steps\n", u_dr,
              r.steps, u_long, steps);
  EXPECT_LT(std::abs(u_dr / u_long - 1), 1e-3);
}

// 1 and 2 threads give the same state to 1e-12 (the element forces are summed per node in a
// fixed order, so in fact bit for bit).
TEST(SolidSolverDeterminism, OneAndTwoThreadsAgree) {
  const std::vector<std::string> loads = {"fixed_nodes: {sets: [end_lo]}",
                                          "external_pressure: {sets: [outer], pressure: 3000 Ba}",
                                          "gravity: {acceleration: [0, -981 cm/s2, 0]}"};
  std::vector<std::vector<double>> x;
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    const SolidModel model(small_tube(), linear_wall(0.5));
    SolidSolver s(model, effects(model, loads), 0.9 * model.stable_time_step());
    for (int k = 0; k < 300; ++k)
      s.step();
    x.push_back(s.state().x);
  }
  double worst = 0;
  for (std::size_t i = 0; i < x[0].size(); ++i)
    worst = std::max(worst, std::abs(x[0][i] - x[1][i]));
  EXPECT_LT(worst, 1e-12);
}

// Restoring a saved state and stepping on reproduces the original continuation bit for bit: the
// coupler's implicit scheme repeats windows from a saved state.
TEST(SolidSolverState, SaveAndRestoreIsExact) {
  omp_set_num_threads(1);
  const SolidModel model(small_tube(), linear_wall(0.5));
  SolidSolver s(model,
                effects(model, {"fixed_nodes: {sets: [end_lo]}",
                                "external_pressure: {sets: [outer], pressure: 2000 Ba}"}),
                0.9 * model.stable_time_step());
  for (int k = 0; k < 50; ++k)
    s.step();
  const SolidState saved = s.state();
  for (int k = 0; k < 50; ++k)
    s.step();
  const SolidState first = s.state();
  s.restore(saved);
  EXPECT_EQ(s.state(), saved);
  for (int k = 0; k < 50; ++k)
    s.step();
  EXPECT_EQ(s.state(), first);
}

}  // namespace
}  // namespace urosim::solid
