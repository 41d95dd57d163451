// The fluid's load on the wall in a window (issue 6, test 2): at every substep the lumen's nodes
// carry the IB points' total force, and over the window the impulse the solid's nodes receive,
// and the momentum they gain, equal the impulse of the scheme's stated force history (1e-10:
// round-off of sums over ~10^3 points and 10 substeps; comparing with the impulse over the
// window itself, half a substep off, misses by 1.5% of the total along x).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "coupler/force_history.hpp"
#include "solid/effects/fluid_load.hpp"
#include "solid/mesh_outputs.hpp"
#include "solid/solid_solver.hpp"
#include "unit/solid/linear_wall.hpp"

namespace urosim::solid {
namespace {

TEST(FluidLoad, NodesCarryThePointsForceAndTheWindowsImpulse) {
  omp_set_num_threads(1);
  TubeSpec t;
  t.length = 1.0;
  t.around = 12;
  t.along = 6;
  const SolidModel model(generate_tube(t), linear_wall(0.3));
  const LumenGrid grid = lumen_grid(model.mesh());
  const geometry::IbPointSet points = lumen_ib_points(model.mesh(), 0.05);
  ASSERT_GT(points.size(), 500);
  // Two windows' forces, so that the extrapolated history has a slope: F_n-1 and F_n (dyn).
  const std::size_t n = 3 * static_cast<std::size_t>(points.size());
  std::vector<double> before(n), start(n);
  for (std::size_t i = 0; i < n; ++i) {
    before[i] = 1e-2 * std::sin(0.7 * static_cast<double>(i));
    start[i] = before[i] + 2e-3 * std::cos(1.3 * static_cast<double>(i) + 0.2);
  }
  coupler::ForceHistory history(1);
  history.begin_window(before);
  history.begin_window(start);

  constexpr long kSubsteps = 10;
  const double dt = 0.5 * model.stable_time_step(), window = kSubsteps * dt;
  auto load = std::make_unique<FluidLoad>(points, grid.node, history);
  FluidLoad* observed = load.get();  // the solver owns it
  observed->set_window(0.0, window);
  std::vector<std::unique_ptr<SolidEffect>> effects;
  effects.push_back(std::move(load));
  SolidSolver solver(model, std::move(effects), dt);

  std::array<double, 3> kicked{}, scale{};
  for (long k = 0; k < kSubsteps; ++k) {
    solver.step();
    const auto& f_ext = solver.state().f_ext;
    std::array<double, 3> applied{};
    for (std::size_t i = 0; i < f_ext.size(); ++i)
      applied[i % 3] += f_ext[i];
    for (int d = 0; d < 3; ++d) {
      EXPECT_NEAR(applied[d], observed->point_total()[d], 1e-12) << "substep " << k;
      EXPECT_NEAR(observed->node_total()[d], observed->point_total()[d], 1e-12);
      kicked[d] += applied[d] * dt;
    }
  }
  std::vector<double> stated;
  const double s0 = coupler::ForceHistory::kicked_from(kSubsteps);
  history.impulse(s0, 1 + s0, window, stated);
  std::array<double, 3> expected{}, momentum{};
  for (std::size_t i = 0; i < stated.size(); ++i) {
    expected[i % 3] += stated[i];
    scale[i % 3] += std::abs(stated[i]);
  }
  const auto& mass = model.mass();
  for (std::size_t i = 0; i < solver.state().v.size(); ++i)
    momentum[i % 3] += mass[i / 3] * solver.state().v[i];
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(kicked[d], expected[d], 1e-10 * scale[d]) << d;
    // Internal and damping forces sum to zero: the momentum gained is the impulse.
    EXPECT_NEAR(momentum[d], expected[d], 1e-10 * scale[d]) << d;
  }
}

}  // namespace
}  // namespace urosim::solid
