// The grid's decomposition over the ranks (fluid/decomposition.hpp) and the ghost exchange
// (fluid/cell_field.hpp), on whatever number of ranks ctest starts.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "fluid/cell_field.hpp"
#include "fluid/decomposition.hpp"

namespace urosim::fluid {
namespace {

int nranks() {
  int n = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

// The boxes tile the grid: every cell in exactly one box, parts along a direction differing by at
// most one cell, and each face neighbour's box adjacent across that face (or wrapped).
TEST(Decomposition, BoxesTileTheGridUnevenly) {
  const std::array<int, 3> cells{13, 7, 10};
  const Decomposition dec(MPI_COMM_WORLD, cells, {true, false, false});
  long total = 0;
  for (int r = 0; r < dec.size(); ++r)
    total += dec.box_of(r).num_cells();
  EXPECT_EQ(total, 13L * 7 * 10);
  for (int i = 0; i < cells[0]; ++i)
    for (int j = 0; j < cells[1]; ++j)
      for (int k = 0; k < cells[2]; ++k) {
        int owners = 0;
        for (int r = 0; r < dec.size(); ++r)
          owners += dec.box_of(r).contains(i, j, k);
        ASSERT_EQ(owners, 1) << i << " " << j << " " << k;
      }
  for (int d = 0; d < 3; ++d) {
    int smallest = 1 << 30, largest = 0;
    for (int r = 0; r < dec.size(); ++r) {
      smallest = std::min(smallest, dec.box_of(r).size(d));
      largest = std::max(largest, dec.box_of(r).size(d));
    }
    EXPECT_LE(largest - smallest, 1) << "direction " << d;
    const Box& me = dec.local();
    for (int side = 0; side < 2; ++side) {
      const int n = dec.neighbour(d, side);
      const bool edge = side == 0 ? dec.at_lower(d) : dec.at_upper(d);
      if (!dec.periodic()[d] && edge) {
        EXPECT_EQ(n, MPI_PROC_NULL);
        continue;
      }
      ASSERT_NE(n, MPI_PROC_NULL);
      const Box& other = dec.box_of(n);
      const int mine = side == 0 ? me.lo[d] : me.hi[d];
      const int theirs = side == 0 ? other.hi[d] : other.lo[d];
      EXPECT_EQ((theirs - mine + cells[d]) % cells[d], 0) << "direction " << d << " side " << side;
    }
  }
}

TEST(Decomposition, RejectsAGridTooSmallForTheRanks) {
  if (nranks() < 2) GTEST_SKIP() << "needs 2 ranks";
  try {
    const Decomposition dec(MPI_COMM_WORLD, {3, 3, 3}, {false, false, false}, {nranks(), 1, 1});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("fluid.grid.cells: 3 cells in direction x cannot be split"),
        std::string::npos)
        << e.what();
  }
  EXPECT_THROW(Decomposition(MPI_COMM_WORLD, {8, 8, 8}, {false, false, false}, {5, 7, 1}),
               InputError);
}

// After the exchange every ghost inside the grid, or across a periodic face, holds its owner's
// value; ghosts beyond a wall keep what they had.
TEST(Decomposition, GhostExchangeFillsFacesEdgesAndCorners) {
  const std::array<int, 3> cells{9, 8, 6};
  const Decomposition dec(MPI_COMM_WORLD, cells, {true, false, true});
  CellField f(dec.local(), 2);
  auto code = [&](int i, int j, int k) { return 1.0 + i + 100.0 * j + 10000.0 * k; };
  const Box& b = dec.local();
  for (int k = b.lo[2]; k < b.hi[2]; ++k)
    for (int j = b.lo[1]; j < b.hi[1]; ++j)
      for (int i = b.lo[0]; i < b.hi[0]; ++i)
        f(i, j, k) = code(i, j, k);
  exchange_ghosts(f, dec);
  const Box& g = f.grown();
  int checked = 0;
  for (int k = g.lo[2]; k < g.hi[2]; ++k)
    for (int j = g.lo[1]; j < g.hi[1]; ++j)
      for (int i = g.lo[0]; i < g.hi[0]; ++i) {
        if (b.contains(i, j, k)) continue;
        if (j < 0 || j >= cells[1]) {  // beyond the walls of y
          EXPECT_EQ(f(i, j, k), 0.0);
          continue;
        }
        const int wi = (i + cells[0]) % cells[0], wk = (k + cells[2]) % cells[2];
        EXPECT_EQ(f(i, j, k), code(wi, j, wk)) << i << " " << j << " " << k;
        ++checked;
      }
  EXPECT_GT(checked, 0);
}

}  // namespace
}  // namespace urosim::fluid
