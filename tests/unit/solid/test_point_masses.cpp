// The wall's mass at each IB point for the Robin coupling (solid/coupled_march.hpp): each node's
// mass shared by the points' area on it, compliances adding over a point's nodes, a held node
// contributing none (hand-computed values; exact but for round-off).
#include <gtest/gtest.h>

#include <cmath>

#include "solid/coupled_march.hpp"

namespace urosim::solid {
namespace {

// Three points on two nodes: on node 0 alone (area 1), halfway (area 2), on node 1 alone (area
// 1). Node areas A_0 = A_1 = 2, masses 2 and 4 g (mesh nodes 5 and 7).
geometry::IbPointSet two_nodes() {
  geometry::IbPointSet p;
  p.node_count = 2;
  p.area = {1, 2, 1};
  p.node = {0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0};
  p.weight = {1, 0, 0, 0, 0.5, 0.5, 0, 0, 1, 0, 0, 0};
  p.x.assign(9, 0.0);
  p.id = {0, 1, 2};
  return p;
}

TEST(PointMasses, NodesMassesSharedByAreaAndHeldNodesHoldThePoint) {
  const auto points = two_nodes();
  const std::vector<int> lumen_nodes{5, 7};
  std::vector<double> mass(8, 1.0);
  mass[5] = 2;
  mass[7] = 4;
  std::vector<unsigned char> free(24, 1);
  const auto m = point_masses(points, lumen_nodes, mass, free);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_NEAR(m[0], 1.0, 1e-14);          // node 0's 1 g/cm2 over area 1
  EXPECT_NEAR(m[1], 1.0 / 0.375, 1e-14);  // 1 / (0.5 * 2 / (2 * 2) + 0.5 * 2 / (4 * 2))
  EXPECT_NEAR(m[2], 2.0, 1e-14);          // node 1's 2 g/cm2 over area 1
  // Node 1 held in all three components: its points are held by it alone or in part.
  for (int d = 0; d < 3; ++d)
    free[3 * 7 + d] = 0;
  const auto held = point_masses(points, lumen_nodes, mass, free);
  EXPECT_NEAR(held[0], 1.0, 1e-14);
  EXPECT_NEAR(held[1], 4.0, 1e-14);  // 1 / (0.5 * 2 / (2 * 2))
  EXPECT_TRUE(std::isinf(held[2]));
}

}  // namespace
}  // namespace urosim::solid
