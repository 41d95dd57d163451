// Thesis 4.2.3 (Table 4.1, Fig 4.7): the mesh study of configs/ch4_mesh.yaml. The von Mises stress
// at the observation node (outer wall, mid-ureter) at the same simulated time, 1 ms, converges
// as the section is refined: measured 7766, 7573, 6708, 6805, 6875 Ba on mesh5 .. mesh1. The test
// runs mesh5, mesh3 and mesh1 (about 6 s on 2 cores) and checks that the refined pair agrees
// within 5% and that mesh3 is nearer to mesh1 than mesh5 is (the thesis's trend: the coarse
// meshes read high).
#include <cmath>

#include "integration/solid_run.hpp"

namespace urosim::testing {
namespace {

double von_mises_at(const std::string& resolution) {
  const SolidRun r = run_solid("configs/ch4_mesh.yaml", {"solid.mesh.resolution=" + resolution},
                               "ch4_mesh_" + resolution);
  EXPECT_EQ(r.status, 0) << r.log;
  if (r.status != 0) return NAN;
  return r.result("observe_node_von_mises_end");
}

TEST(Ch4MeshStudy, VonMisesAtTheObservationNodeConverges) {
  const double coarse = von_mises_at("mesh5");
  const double mid = von_mises_at("mesh3");
  const double fine = von_mises_at("mesh1");
  ASSERT_TRUE(std::isfinite(coarse) && std::isfinite(mid) && std::isfinite(fine));
  EXPECT_GT(fine, 0.0);
  EXPECT_LT(std::abs(mid / fine - 1.0), 0.05) << mid << " vs " << fine;
  EXPECT_LT(std::abs(mid - fine), std::abs(coarse - fine)) << coarse << " " << mid << " " << fine;
}

}  // namespace
}  // namespace urosim::testing
