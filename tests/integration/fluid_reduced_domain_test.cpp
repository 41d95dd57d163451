// The reduced domain (issue 4; thesis 4.3, "removing the unused blocks"): cells of removed blocks
// are neither stored nor solved, and the faces to them are free slip.
// - With every block kept, the run is the whole-box run, on 1 to 4 ranks (test 6's "the same with
//   a reduced domain of several active blocks").
// - A channel cut in half by removing its upper blocks is, by the free-slip cut's symmetry, the
//   lower half of the whole channel: the same fields there, to the pressure tolerance.
#include "common/error.hpp"
#include "fluid_run.hpp"

namespace urosim::testing {
namespace {

// max |a - b| / max |b| over the entries of `field` whose y index is below `rows` (of ny, the
// dataset being (nz, ny, nx)).
double lower_rows_difference(const std::filesystem::path& a, const std::filesystem::path& b,
                             const std::string& field, int nx, int ny, int rows) {
  const auto x = read_h5(a / "checkpoint.h5", "/fields/" + field);
  const auto y = read_h5(b / "checkpoint.h5", "/fields/" + field);
  if (x.size() != y.size() || x.empty()) return 1.0;
  double diff = 0, scale = 0;
  for (std::size_t n = 0; n < x.size(); ++n) {
    if (static_cast<int>(n / nx % ny) >= rows) continue;
    diff = std::max(diff, std::abs(x[n] - y[n]));
    scale = std::max(scale, std::abs(y[n]));
  }
  return scale > 0 ? diff / scale : diff;
}

TEST(FluidReducedDomain, EveryBlockKeptIsTheWholeBoxOnOneToFourRanks) {
  const std::vector<std::string> base{"fluid.grid.cells=[32,32,4]", "fluid.grid.upper=[1,1,0.125]",
                                      "time.max_steps=30", "fluid.pressure_solver.tolerance=1e-12",
                                      "fluid.checkpoint.every=0"};
  const auto whole = run_fluid("configs/cavity.yaml", base, "fluid_blocks_whole", 1);
  ASSERT_EQ(whole.status, 0) << whole.log;
  auto sets = base;
  sets.push_back(
      "fluid.grid.blocks={size: [8, 8, 4], inside: {lower: [0, 0, 0], upper: [1, 1, 0.125]}}");
  for (int ranks : {1, 2, 3, 4}) {
    const auto blocks = run_fluid("configs/cavity.yaml", sets, cat("fluid_blocks_", ranks), ranks);
    ASSERT_EQ(blocks.status, 0) << blocks.log;
    EXPECT_EQ(blocks.summary["resolution"]["fluid_blocks"].as<int>(), 16);
    for (const char* f : {"u", "v", "p"}) {
      const int nx = f[0] == 'u' ? 33 : 32, ny = f[0] == 'v' ? 33 : 32;
      EXPECT_LT(lower_rows_difference(blocks.out, whole.out, f, nx, ny, ny), 1e-9)
          << f << " on " << ranks << " ranks";
    }
  }
}

TEST(FluidReducedDomain, AChannelCutByFreeSlipIsTheWholeChannelsLowerHalf) {
  // 4 x 16 x 2 cells, 1 cm between the plates; the blocks (2 x 8 x 2 cells) of y < 0.5 cm kept.
  const std::vector<std::string> base{"fluid.checkpoint.every=0"};
  const auto whole = run_fluid("configs/poiseuille_channel.yaml", base, "fluid_half_whole", 1);
  ASSERT_EQ(whole.status, 0) << whole.log;
  auto sets = base;
  sets.push_back(
      "fluid.grid.blocks={size: [2, 8, 2], inside: {lower: [0, 0, 0], upper: [1, 0.49, 0.25]}}");
  for (int ranks : {1, 2}) {
    const auto half =
        run_fluid("configs/poiseuille_channel.yaml", sets, cat("fluid_half_", ranks), ranks);
    ASSERT_EQ(half.status, 0) << half.log;
    EXPECT_EQ(half.summary["resolution"]["fluid_cells"].as<long>(), 4 * 8 * 2);
    EXPECT_TRUE(half.summary["results"]["steady"].as<bool>());
    EXPECT_LT(lower_rows_difference(half.out, whole.out, "u", 5, 16, 8), 1e-9) << ranks;
    EXPECT_LT(lower_rows_difference(half.out, whole.out, "p", 4, 16, 8), 1e-9) << ranks;
    // Half the flow, through half the outlet.
    EXPECT_NEAR(2 * half.result("flow_rate_outlet") / whole.result("flow_rate_outlet"), 1.0, 1e-9);
  }
}

}  // namespace
}  // namespace urosim::testing
