// The ownership map (common/ownership.hpp) that the fluid and the coupler share.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "common/ownership.hpp"

namespace urosim {
namespace {

// A 4 x 4 x 2 grid of 0.5 cm cells from (-1, 0, 0) in four boxes of 2 x 2 x 2 cells, ranks 0-3.
Ownership four() {
  std::vector<OwnedBox> boxes;
  for (int b = 0; b < 2; ++b)
    for (int a = 0; a < 2; ++a)
      boxes.push_back({{2 * a, 2 * b, 0}, {2 * a + 2, 2 * b + 2, 2}, a + 2 * b});
  return Ownership({-1, 0, 0}, {0.5, 0.5, 0.5}, {4, 4, 2}, boxes);
}

TEST(Ownership, EachPointHasTheRankOfTheBoxOfItsCell) {
  const Ownership o = four();
  EXPECT_EQ(o.owner({-0.9, 0.1, 0.1}), 0);
  EXPECT_EQ(o.owner({0.9, 0.1, 0.9}), 1);
  EXPECT_EQ(o.owner({-0.9, 1.9, 0.5}), 2);
  EXPECT_EQ(o.owner({0.9, 1.9, 0.5}), 3);
  // On an edge between boxes: the cell above it (floor), so the upper box.
  EXPECT_EQ(o.owner({0.0, 0.5, 0.5}), 1);
  EXPECT_EQ(o.owner({-0.5, 1.0, 0.5}), 2);
  // The grid's lower faces are in, its upper faces out.
  EXPECT_EQ(o.owner({-1.0, 0.0, 0.0}), 0);
  EXPECT_EQ(o.owner({1.0, 0.5, 0.5}), -1);
  EXPECT_EQ(o.owner({0.5, 2.0, 0.5}), -1);
  EXPECT_EQ(o.owner({-1.01, 0.5, 0.5}), -1);
  EXPECT_EQ(o.owner({0.5, 0.5, std::numeric_limits<double>::quiet_NaN()}), -1);
  EXPECT_EQ(o.box_of({0.9, 1.9, 0.5}), 3);
}

// Every cell centre of the grid agrees with a brute-force search of the boxes.
TEST(Ownership, AgreesWithASearchOfTheBoxesOnAReducedDomain) {
  // Blocks of 3 x 2 x 5 cells of a 12 x 6 x 10 grid, a checkerboard of them kept, ranks by run.
  std::vector<OwnedBox> boxes;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i)
        if ((i + j + k) % 2 == 0)
          boxes.push_back({{3 * i, 2 * j, 5 * k},
                           {3 * i + 3, 2 * j + 2, 5 * k + 5},
                           static_cast<int>(boxes.size()) / 4});
  const Ownership o({0, 0, 0}, {0.1, 0.2, 0.3}, {12, 6, 10}, boxes);
  int wrong = 0, owned = 0;
  for (int k = 0; k < 10; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 12; ++i) {
        int want = -1;
        for (const OwnedBox& b : boxes)
          if (i >= b.lo[0] && i < b.hi[0] && j >= b.lo[1] && j < b.hi[1] && k >= b.lo[2] &&
              k < b.hi[2])
            want = b.rank;
        wrong += o.owner({(i + 0.5) * 0.1, (j + 0.5) * 0.2, (k + 0.5) * 0.3}) != want;
        owned += want >= 0;
      }
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(owned, 360);  // half the 720 cells
}

TEST(Ownership, RefusesOverlappingBoxesAndABadGrid) {
  EXPECT_THROW(Ownership({0, 0, 0}, {1, 1, 1}, {4, 4, 4},
                         {{{0, 0, 0}, {3, 4, 4}, 0}, {{2, 0, 0}, {4, 4, 4}, 1}}),
               InputError);
  EXPECT_THROW(Ownership({0, 0, 0}, {1, 0, 1}, {4, 4, 4}, {}), InputError);
}

}  // namespace
}  // namespace urosim
