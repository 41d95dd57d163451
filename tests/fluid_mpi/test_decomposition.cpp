// The grid's whole-box decomposition over the ranks (fluid/decomposition.hpp) and the ghost
// exchange (fluid/ghost_exchange.hpp), on whatever number of ranks ctest starts.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "fluid/cell_field.hpp"
#include "fluid/decomposition.hpp"
#include "fluid/ghost_exchange.hpp"
#include "fluid/grid.hpp"

namespace urosim::fluid {
namespace {

int nranks() {
  int n = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

bool same_box(const Box& a, const Box& b) {
  return a.lo == b.lo && a.hi == b.hi;
}

// The default process grid cuts where the halo is least, not where the counts balance: across z
// for Domain 4's long box (MPI_Dims_create: across x, 7 times the cells on the cut), across z
// for a cube (the tie), around a direction too thin to split, keeping the given entries.
TEST(Decomposition, ProcessGridCutsTheLeastHalo) {
  using D = std::array<int, 3>;
  const std::array<bool, 3> kWalls{false, false, false};
  EXPECT_EQ(process_grid(2, {64, 448, 680}, kWalls, {0, 0, 0}, 2), (D{1, 1, 2}));
  EXPECT_EQ(process_grid(2, {64, 64, 64}, kWalls, {0, 0, 0}, 2), (D{1, 1, 2}));
  EXPECT_EQ(process_grid(4, {64, 64, 64}, kWalls, {0, 0, 0}, 2), (D{1, 2, 2}));
  EXPECT_EQ(process_grid(8, {64, 64, 64}, kWalls, {0, 0, 0}, 2), (D{2, 2, 2}));
  EXPECT_EQ(process_grid(4, {64, 448, 680}, kWalls, {0, 0, 0}, 2), (D{1, 2, 2}));
  EXPECT_EQ(process_grid(2, {64, 64, 3}, kWalls, {0, 0, 0}, 2), (D{1, 2, 1}));
  EXPECT_EQ(process_grid(2, {64, 64, 64}, kWalls, {2, 0, 0}, 2), (D{2, 1, 1}));
  EXPECT_EQ(process_grid(6, {6, 4, 2}, kWalls, {0, 0, 0}, 2), (D{3, 2, 1}));
  // A periodic direction cut in two has two cuts, not one.
  EXPECT_EQ(process_grid(2, {64, 64, 64}, {false, false, true}, {0, 0, 0}, 2), (D{1, 2, 1}));
  EXPECT_EQ(process_grid(4, {3, 3, 3}, kWalls, {0, 0, 0}, 2), (D{0, 0, 0}));  // none fits
}

// The patches tile the grid: one per rank, patch r owned by rank r, every cell in exactly one
// patch, parts along a direction differing by at most one cell, and across each face of a patch
// (wrapped across a periodic face) the patch of the process grid's next rank, adjacent there and
// spanning the same cells in the other two directions.
TEST(Decomposition, BoxesTileTheGridUnevenly) {
  const std::array<int, 3> cells{13, 7, 10};
  const Decomposition dec(MPI_COMM_WORLD, cells, {true, false, false});
  EXPECT_FALSE(dec.reduced());
  EXPECT_EQ(dec.dims()[0] * dec.dims()[1] * dec.dims()[2], dec.size());
  const auto& all = dec.all_patches();
  ASSERT_EQ(static_cast<int>(all.size()), dec.size());
  for (int r = 0; r < dec.size(); ++r)
    EXPECT_EQ(dec.owner(r), r);
  ASSERT_EQ(dec.patches().size(), 1u);
  EXPECT_TRUE(same_box(dec.patches()[0], all[dec.rank()]));
  EXPECT_TRUE(same_box(dec.local(), all[dec.rank()]));
  EXPECT_EQ(dec.active_cells(), 13L * 7 * 10);
  long total = 0;
  for (const Box& b : all)
    total += b.num_cells();
  EXPECT_EQ(total, 13L * 7 * 10);
  for (int i = 0; i < cells[0]; ++i)
    for (int j = 0; j < cells[1]; ++j)
      for (int k = 0; k < cells[2]; ++k) {
        int owners = 0;
        for (const Box& b : all)
          owners += b.contains(i, j, k);
        ASSERT_EQ(owners, 1) << i << " " << j << " " << k;
      }
  for (int d = 0; d < 3; ++d) {
    int smallest = 1 << 30, largest = 0;
    for (const Box& b : all) {
      smallest = std::min(smallest, b.size(d));
      largest = std::max(largest, b.size(d));
    }
    EXPECT_LE(largest - smallest, 1) << "direction " << d;
    const Box& me = dec.local();
    for (int side = 0; side < 2; ++side) {
      // The first cell beyond the face, wrapped; none beyond a wall.
      std::array<int, 3> beyond = me.lo;
      beyond[d] = side == 0 ? me.lo[d] - 1 : me.hi[d];
      const bool wall = beyond[d] < 0 || beyond[d] >= cells[d];
      if (wall && !dec.periodic()[d]) {
        EXPECT_FALSE(dec.active(beyond[0], beyond[1], beyond[2]));
        continue;
      }
      beyond[d] = (beyond[d] + cells[d]) % cells[d];
      int n = -1;
      for (int r = 0; r < dec.size(); ++r)
        if (all[r].contains(beyond[0], beyond[1], beyond[2])) n = r;
      ASSERT_GE(n, 0) << "direction " << d << " side " << side;
      const Box& other = all[n];
      const int mine = side == 0 ? me.lo[d] : me.hi[d];
      const int theirs = side == 0 ? other.hi[d] : other.lo[d];
      EXPECT_EQ((theirs - mine + cells[d]) % cells[d], 0) << "direction " << d << " side " << side;
      for (int e = 0; e < 3; ++e)
        if (e != d) {
          EXPECT_EQ(other.lo[e], me.lo[e]) << "direction " << d << " side " << side;
          EXPECT_EQ(other.hi[e], me.hi[e]) << "direction " << d << " side " << side;
        }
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
// value; ghosts beyond a wall keep what they had. For the cells and for the faces of each
// direction (a wall direction has one face more than cells), one and two ghost layers.
TEST(Decomposition, GhostExchangeFillsFacesEdgesAndCorners) {
  const std::array<int, 3> cells{9, 8, 6};
  const Decomposition dec(MPI_COMM_WORLD, cells, {true, false, true});
  auto code = [&](int i, int j, int k) { return 1.0 + i + 100.0 * j + 10000.0 * k; };
  const double sentinel = -0.5;
  for (Centring c : {Centring::kCell, Centring::kFaceX, Centring::kFaceY, Centring::kFaceZ})
    for (int ghosts : {1, 2}) {
      const int fd = static_cast<int>(c);  // the face direction, -1 for the cells
      // The global index range of the centring: one face more across a wall.
      std::array<int, 3> extent = cells;
      if (fd >= 0 && !dec.periodic()[fd]) extent[fd] += 1;
      const std::vector<Box> boxes = centred_boxes(dec, c);
      ASSERT_EQ(boxes.size(), 1u);
      Box expected = dec.local();
      if (fd >= 0 && !dec.periodic()[fd] && expected.hi[fd] == cells[fd]) expected.hi[fd] += 1;
      EXPECT_TRUE(same_box(boxes[0], expected)) << "centring " << fd;
      PatchField f(boxes, ghosts);
      ASSERT_EQ(f.size(), 1u);
      std::fill(f[0].data().begin(), f[0].data().end(), sentinel);
      assign(f, code);
      const GhostExchange exchange(dec, c, ghosts);
      exchange.fill(f);
      const Box& b = f[0].box();
      long checked = 0, walls = 0;
      for_each_cell(f[0].grown(), [&](int i, int j, int k) {
        const double v = f[0](i, j, k);
        if (b.contains(i, j, k)) {
          EXPECT_EQ(v, code(i, j, k));
          return;
        }
        std::array<int, 3> w{i, j, k};
        bool inside = true;
        for (int d = 0; d < 3; ++d) {
          if (dec.periodic()[d])
            w[d] = (w[d] + extent[d]) % extent[d];
          else if (w[d] < 0 || w[d] >= extent[d])
            inside = false;
        }
        if (!inside) {  // beyond the walls of y
          EXPECT_EQ(v, sentinel) << "centring " << fd << " ghosts " << ghosts << ": " << i << " "
                                 << j << " " << k;
          ++walls;
          return;
        }
        EXPECT_EQ(v, code(w[0], w[1], w[2]))
            << "centring " << fd << " ghosts " << ghosts << ": " << i << " " << j << " " << k;
        ++checked;
      });
      EXPECT_GT(checked, 0);
      // A patch at a wall of y has ghosts beyond it.
      if (b.lo[1] == 0 || b.hi[1] >= cells[1]) {
        EXPECT_GT(walls, 0);
      }
    }
}

}  // namespace
}  // namespace urosim::fluid
