// Acceptance test 1 of the solid (issue 2): the thick-walled tube at 1 Ba external pressure, where
// geometric nonlinearity is below 1e-4, against Lame (validation.md): axially free ends -> the
// open-ended formula (the thesis's Eq 3.11); clamped ends -> plane strain at mid-length. Over three
// meshes with refinement ratio ~1.4 the error must fall; the observed order is printed.
// The thesis's 8 cm tube: clamped ends leave an axial strain of order (end-layer slack) / length
// at mid-length (0.5% of u_r on a 2 cm tube at these meshes), so shorter tubes are not plane strain
// enough. The default suite runs three coarse meshes, the Long variant three finer ones.
#include <cmath>
#include <cstdio>

#include "integration/solid_run.hpp"
#include "support/axisymmetric_tube_1d.hpp"

namespace urosim::testing {
namespace {

struct Level {
  int around, through, along;
};

struct Case {
  bool clamped;
  double length_cm;
  std::vector<Level> levels;
};

void run_lame_study(const Case& c, const std::string& tag) {
  std::vector<double> errors, sizes;
  std::printf("\nLame, %s ends, tube %.0f cm, 1 Ba external follower pressure\n",
              c.clamped ? "clamped" : "axially free", c.length_cm);
  std::printf("%8s %8s %8s %10s %14s %14s %10s\n", "around", "through", "along", "tets",
              "u_r(ro) 3D", "Lame", "error");
  for (const auto& l : c.levels) {
    const std::string name = tag + "_" + std::to_string(l.around);
    const auto r = run_solid(
        "configs/thick_tube_linear.yaml",
        {"solid.mesh.length=" + std::to_string(c.length_cm) + " cm",
         "solid.mesh.around=" + std::to_string(l.around),
         "solid.mesh.through=" + std::to_string(l.through),
         "solid.mesh.along=" + std::to_string(l.along),
         std::string("solid.effects.0.fixed_nodes.components=") + (c.clamped ? "xyz" : "xy"),
         "solid.effects.2.external_pressure.pressure=1 Ba"},
        name);
    ASSERT_EQ(r.status, 0) << r.log;
    const double ri = r.quantity("solid.mesh.inner_radius", Dim::length);
    const double ro = r.quantity("solid.mesh.outer_radius", Dim::length);
    const double E = r.quantity("solid.material.young", Dim::pressure);
    const double nu = r.quantity("solid.material.poisson", Dim::none);
    const double p = r.quantity("solid.effects.2.external_pressure.pressure", Dim::pressure);
    const double exact = c.clamped ? reference::lame_plane_strain(ri, ro, E, nu, 0.0, p, ro)
                                   : reference::lame_open_ended(ri, ro, E, nu, 0.0, p, ro);
    const double u = r.result("outer_radial_displacement_mid");
    const double err = std::abs(u / exact - 1.0);
    std::printf("%8d %8d %8d %10ld %14.6e %14.6e %9.3f%%\n", l.around, l.through, l.along,
                r.summary["resolution"]["solid_elements"].as<long>(), u, exact, 100 * err);
    errors.push_back(err);
    sizes.push_back(1.0 / l.around);
  }
  for (std::size_t k = 1; k < errors.size(); ++k) {
    const double order = std::log(errors[k - 1] / errors[k]) / std::log(sizes[k - 1] / sizes[k]);
    std::printf("observed order between levels %zu and %zu: %.2f\n", k, k + 1, order);
    EXPECT_LT(errors[k], errors[k - 1]) << "the error must fall with refinement";
  }
  // 2%: the bound; the finest level must meet it.
  EXPECT_LT(errors.back(), 0.02);
}

// Refinement ratio ~1.4 in every direction between levels.
const std::vector<Level> kCoarse = {{16, 2, 40}, {23, 3, 56}, {32, 4, 80}};
const std::vector<Level> kFine = {{24, 2, 80}, {34, 3, 112}, {48, 4, 160}};

TEST(LameTube, AxiallyFreeEndsMatchOpenEndedFormula) {
  run_lame_study({false, 8.0, kCoarse}, "lame_free");
}
TEST(LameTube, ClampedEndsMatchPlaneStrainAtMidLength) {
  run_lame_study({true, 8.0, kCoarse}, "lame_clamped");
}
TEST(LongLameTube, AxiallyFreeThesisTube) {
  run_lame_study({false, 8.0, kFine}, "lame_free_long");
}
TEST(LongLameTube, ClampedThesisTube) {
  run_lame_study({true, 8.0, kFine}, "lame_clamped_long");
}

}  // namespace
}  // namespace urosim::testing
