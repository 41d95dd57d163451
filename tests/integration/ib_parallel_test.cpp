// Issue 5's test 5: walls crossing sub-domain edges give the same result on 1, 2 and 4 ranks.
// The rigid pipe (its points on every rank's edge) and the moving channel, split across its
// planes with the upper wall about y = 0, where 2 and 4 ranks cut: its points move from rank to
// rank every half period. Tight tolerances, a few steps each.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "integration/fluid_run.hpp"

namespace urosim::testing {
namespace {

const std::vector<std::string> kTight{
    "fluid.pressure_solver.tolerance=1e-13", "fluid.viscous_solver.tolerance=1e-13",
    "fluid.immersed_boundary.tolerance=1e-9", "fluid.immersed_boundary.max_iterations=40",
    "diagnostics=[]"};
const std::vector<std::string> kCrossing{
    "fluid.ranks=[1, 0, 1]",
    "fluid.effects.0.prescribed_wall.centre=[1 cm, -0.1 cm, 0.0166667 cm]"};

std::vector<std::string> with(std::vector<std::string> sets, const std::vector<std::string>& more) {
  sets.insert(sets.end(), more.begin(), more.end());
  return sets;
}

void expect_rank_independent(const std::string& scene, const std::vector<std::string>& sets,
                             const std::string& name, double tolerance) {
  const FluidRun one = run_fluid(scene, sets, name + "_1", 1);
  ASSERT_EQ(one.status, 0) << one.log;
  for (const int ranks : {2, 4}) {
    const FluidRun many = run_fluid(scene, sets, cat(name, "_", ranks), ranks);
    ASSERT_EQ(many.status, 0) << many.log;
    for (const char* q : {"max_velocity", "kinetic_energy"})
      EXPECT_NEAR(many.result(q) / one.result(q), 1.0, tolerance) << q << " on " << ranks;
  }
}

// The multi-direct loop: the same iterations on any decomposition, so round-off apart (1e-15
// measured; 1e-8 asked).
TEST(IbParallel, RigidPipeIsRankIndependent) {
  expect_rank_independent(
      "configs/ib_pipe_poiseuille.yaml",
      with(kTight, {"fluid.grid.cells=[26, 26, 4]", "fluid.grid.lower=[-0.8125 cm, -0.8125 cm, 0]",
                    "fluid.grid.upper=[0.8125 cm, 0.8125 cm, 0.25 cm]", "time.end=0.1 s"}),
      "ib_pipe_ranks", 1e-8);
}

TEST(IbParallel, MovingChannelIsRankIndependent) {
  expect_rank_independent("configs/peristaltic_channel.yaml",
                          with(with(kTight, kCrossing),
                               {"time.end=0.06 s", "fluid.immersed_boundary.method=multi_direct"}),
                          "ib_channel_ranks", 1e-8);
}

// The conjugate gradient (the moving wall's default) too: 2e-11 measured. (Before the points
// took their forces along when they changed rank, the predictors differed and so did the
// stalls: 3e-6.)
TEST(IbParallel, MovingChannelByConjugateGradientIsRankIndependent) {
  expect_rank_independent("configs/peristaltic_channel.yaml",
                          with(with(kTight, kCrossing), {"time.end=0.1 s"}), "ib_channel_cg_ranks",
                          1e-4);
}

}  // namespace
}  // namespace urosim::testing
