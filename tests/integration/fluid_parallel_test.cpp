// The fluid over MPI ranks (issue 4, tests 6-7): the same run on 1, 2, 3 and 4 ranks gives the
// same fields to 1e-9 at a pressure tolerance of 1e-12, and a run stopped at step k and
// restarted from its checkpoint ends where the uninterrupted run does (1e-12), on the same
// number of ranks or another.
#include "common/error.hpp"
#include "fluid_run.hpp"

namespace urosim::testing {
namespace {

// The largest difference of the velocity components over the largest speed, and of the
// pressure over its largest value: a component that is zero but for round-off (w in a 2D flow)
// is measured against the flow, not against its own noise.
double largest_difference(const std::filesystem::path& a, const std::filesystem::path& b) {
  const auto fa = a / "checkpoint.h5", fb = b / "checkpoint.h5";
  double diff = 0, speed = 0;
  for (const char* f : {"/fields/u", "/fields/v", "/fields/w"}) {
    const auto x = read_h5(fa, f), y = read_h5(fb, f);
    if (x.size() != y.size() || x.empty()) return 1.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      diff = std::max(diff, std::abs(x[i] - y[i]));
      speed = std::max(speed, std::abs(y[i]));
    }
  }
  return std::max(diff / speed,
                  relative_difference(read_h5(fa, "/fields/p"), read_h5(fb, "/fields/p")));
}

struct Case {
  std::string scene;
  std::vector<std::string> sets;
};

// The cavity (all-Neumann pressure, Crank-Nicolson's Helmholtz solves, a moving wall) and the
// channel (pressure faces, explicit viscous term), 30 steps each from a developing state.
const std::vector<Case> kCases{
    {"configs/cavity.yaml",
     {"fluid.grid.cells=[32,32,4]", "fluid.grid.upper=[1,1,0.125]", "time.max_steps=30",
      "fluid.pressure_solver.tolerance=1e-12"}},
    {"configs/poiseuille_channel.yaml",
     {"fluid.viscous=explicit", "time.fluid_dt=auto", "fluid.grid.cells=[12,16,4]",
      "time.max_steps=30", "fluid.pressure_solver.tolerance=1e-12"}}};

TEST(FluidParallel, SameFieldsOnOneToFourRanks) {
  for (std::size_t c = 0; c < kCases.size(); ++c) {
    auto sets = kCases[c].sets;
    sets.push_back("fluid.checkpoint.every=0");
    const auto one = run_fluid(kCases[c].scene, sets, cat("fluid_ranks_", c, "_1"), 1);
    ASSERT_EQ(one.status, 0) << one.log;
    for (int ranks : {2, 3, 4}) {
      const auto many = run_fluid(kCases[c].scene, sets, cat("fluid_ranks_", c, "_", ranks), ranks);
      ASSERT_EQ(many.status, 0) << many.log;
      EXPECT_EQ(many.summary["resolution"]["fluid_ranks"].as<int>(), ranks);
      EXPECT_LT(largest_difference(many.out, one.out), 1e-9)
          << kCases[c].scene << " on " << ranks << " ranks";
    }
  }
}

TEST(FluidParallel, RestartFromACheckpointEndsWhereTheWholeRunDoes) {
  for (std::size_t c = 0; c < kCases.size(); ++c) {
    auto sets = kCases[c].sets;
    sets.push_back("fluid.checkpoint.every=0");
    const auto whole = run_fluid(kCases[c].scene, sets, cat("fluid_restart_", c, "_whole"), 2);
    ASSERT_EQ(whole.status, 0) << whole.log;
    sets.push_back("time.max_steps=15");
    const auto first = run_fluid(kCases[c].scene, sets, cat("fluid_restart_", c, "_first"), 2);
    ASSERT_EQ(first.status, 0) << first.log;
    EXPECT_EQ(first.summary["steps"]["fluid"].as<int>(), 15);
    sets.push_back("fluid.checkpoint.restart=" + (first.out / "checkpoint.h5").string());
    // The second half on the same ranks, and on one (decomposition independence of the file).
    for (int ranks : {2, 1}) {
      const auto second =
          run_fluid(kCases[c].scene, sets, cat("fluid_restart_", c, "_second_", ranks), ranks);
      ASSERT_EQ(second.status, 0) << second.log;
      EXPECT_EQ(second.summary["steps"]["fluid"].as<int>(), 30);
      EXPECT_LT(largest_difference(second.out, whole.out), ranks == 2 ? 1e-12 : 1e-9)
          << kCases[c].scene << ", second half on " << ranks << " rank(s)";
    }
  }
}

}  // namespace
}  // namespace urosim::testing
