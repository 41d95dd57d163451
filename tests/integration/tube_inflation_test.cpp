// Acceptance tests 2 and 4 of the solid (issue 2): finite strain under inflation. The clamped tube
// under an internal follower pressure of 500-3000 Ba against an independent 1D axisymmetric
// plane-strain solution of the same law (Eq 2.45 with E/(1 - 2 nu), tests/support), within 2%
// (linear wall) and 3% (the nonlinear table). Clamped ends make mid-length plane strain (the end
// layer decays as exp(-8 z / cm) for this wall), so the 2 cm tube of the default suite suffices.
// The Long test prints the thesis's external loads (above the buckling pressure), without
// asserting: the 3D result, the 1D solution, both Lame variants and Tables 3.1, 3.3 and 3.4.
#include <cmath>
#include <cstdio>
#include <fstream>

#include "integration/solid_run.hpp"
#include "solid/materials/wall_material.hpp"
#include "support/axisymmetric_tube_1d.hpp"

namespace urosim::testing {
namespace {

// The coarsest mesh that meets the bound with margin: at (24, 3) the linear wall is 2.3% off at
// 2000 Ba, at (36, 5) 0.5%, at (48, 6) 0.0% (circumference and wall resolution dominate).
const std::vector<std::string> kCoarseTube = {"solid.mesh.length=2 cm", "solid.mesh.around=36",
                                              "solid.mesh.through=5", "solid.mesh.along=16"};

std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string>& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

reference::Tube1D tube_1d(const SolidRun& r, bool table) {
  reference::Tube1D t;
  t.inner_radius = r.quantity("solid.mesh.inner_radius", Dim::length);
  t.outer_radius = r.quantity("solid.mesh.outer_radius", Dim::length);
  t.poisson = r.quantity("solid.material.poisson", Dim::none);
  if (table) {
    const auto file =
        source_dir() / "configs" / r.scene["solid"]["material"]["table"].as<std::string>();
    const auto g = solid::ShearModulusTable::from_csv(file);
    t.table_strain = g.strains();
    t.table_shear_modulus = g.moduli();
  } else {
    t.shear_modulus = r.quantity("solid.material.young", Dim::pressure) / (2 * (1 + t.poisson));
  }
  return t;
}

/// Inner radial displacement of the 3D tube at mid-length: the lumen nodes, like the outer ones.
void inflation_study(const std::string& scene, bool table, double tolerance) {
  std::printf("\n%s: clamped tube, internal follower pressure\n", scene.c_str());
  std::printf("%10s %14s %14s %9s %14s %14s\n", "P (Ba)", "u_r(ro) 3D", "u_r(ro) 1D", "error",
              "3D u/P", "1D u/P");
  std::vector<double> c3, c1;
  for (double p : {500.0, 1000.0, 2000.0, 3000.0}) {
    const auto r =
        run_solid(scene,
                  with(kCoarseTube,
                       {"solid.effects.2.external_pressure.sets=[inner]",
                        "solid.effects.2.external_pressure.pressure=" + std::to_string(p) + " Ba"}),
                  (table ? "inflate_nl_" : "inflate_lin_") + std::to_string(static_cast<int>(p)));
    ASSERT_EQ(r.status, 0) << r.log;
    const auto tube = tube_1d(r, table);
    reference::TubeLoad load;
    load.inner_pressure = r.quantity("solid.effects.2.external_pressure.pressure", Dim::pressure);
    const auto ref = reference::solve_tube_1d(tube, load);
    ASSERT_TRUE(ref.converged) << ref.failure;
    const double u = r.result("outer_radial_displacement_mid");
    const double err = std::abs(u / ref.u_outer - 1);
    std::printf("%10.0f %14.6e %14.6e %8.3f%% %14.6e %14.6e\n", p, u, ref.u_outer, 100 * err, u / p,
                ref.u_outer / p);
    EXPECT_LT(err, tolerance) << "at " << p << " Ba";
    c3.push_back(u / p);
    c1.push_back(ref.u_outer / p);
  }
  // Displacement per unit load must change with load as the 1D solution (the table) implies:
  // the same sign of change at every step, and the 3D change within the tolerance of the 1D one.
  for (std::size_t k = 1; k < c3.size(); ++k) {
    const double d3 = c3[k] / c3[k - 1] - 1, d1 = c1[k] / c1[k - 1] - 1;
    std::printf("compliance change %zu->%zu: 3D %+.4f, 1D %+.4f\n", k, k + 1, d3, d1);
    EXPECT_EQ(d3 > 0, d1 > 0);
    EXPECT_NEAR(d3, d1, tolerance);
  }
}

TEST(TubeInflation, LinearWallMatches1DFiniteStrainWithin2Percent) {
  inflation_study("configs/thick_tube_linear.yaml", false, 0.02);
}

TEST(TubeInflation, NonlinearWallMatches1DFiniteStrainWithin3Percent) {
  inflation_study("configs/thick_tube_nonlinear.yaml", true, 0.03);
}

/// The thesis's loads, printed beside its tables (no assertion: above the buckling pressure a
/// round answer is not guaranteed, errata.md).
void print_external(const std::string& scene, bool table, const std::string& thesis_csv) {
  std::map<double, double> thesis;
  std::ifstream in(source_dir().parent_path() / "shared" / "reference" / thesis_csv);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#' || !std::isdigit(static_cast<unsigned char>(line[0])))
      continue;
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');)
      v.push_back(std::stod(cell));
    // Table 3.3 is force, pressure, u; Tables 3.1 and 3.4 start with the pressure.
    if (thesis_csv.find("3_3") != std::string::npos)
      thesis[v[1]] = v[2];
    else
      thesis[v[0]] = v.back();
  }
  std::printf("\n%s, external loads (thesis %s); u_r(ro) in cm, inward positive as the thesis\n",
              scene.c_str(), thesis_csv.c_str());
  std::printf("%8s %10s %11s %11s %11s %11s %11s %10s\n", "P (Ba)", "variant", "3D", "1D follow",
              "1D dead", "Lame open", "Lame p.s.", "thesis");
  for (const auto& [p, u_thesis] : thesis) {
    for (const std::string variant : {"follower", "radial_nodal_forces"}) {
      std::vector<std::string> sets = {
          "solid.mesh.around=32", "solid.mesh.through=3", "solid.mesh.along=80",
          "solid.effects.2.external_pressure.pressure=" + std::to_string(p) + " Ba",
          "solid.effects.2.external_pressure.variant=" + variant};
      if (variant != "follower")
        sets.push_back("solid.effects.2.external_pressure.area_per_node=0.008 cm2");
      const auto r = run_solid(
          scene, sets,
          "external_" + std::to_string(static_cast<int>(p)) + "_" + variant + (table ? "_nl" : ""));
      const std::string u3 = r.status == 0
                                 ? std::to_string(-r.result("outer_radial_displacement_mid"))
                                 : std::string("failed");
      const auto tube = tube_1d(scene_only(scene), table);
      reference::TubeLoad follow, dead;
      follow.outer_pressure = dead.outer_pressure = p;
      dead.outer_dead = true;
      const auto f1 = reference::solve_tube_1d(tube, follow);
      const auto d1 = reference::solve_tube_1d(tube, dead);
      const double E = 2 * tube.small_strain_shear_modulus() * (1 + tube.poisson);
      std::printf("%8.0f %10s %11s %11.5f %11.5f %11.5f %11.5f %10.5f\n", p,
                  variant == "follower" ? "follower" : "per-node", u3.c_str(),
                  f1.converged ? -f1.u_outer : NAN, d1.converged ? -d1.u_outer : NAN,
                  -reference::lame_open_ended(tube.inner_radius, tube.outer_radius, E, tube.poisson,
                                              0, p, tube.outer_radius),
                  -reference::lame_plane_strain(tube.inner_radius, tube.outer_radius, E,
                                                tube.poisson, 0, p, tube.outer_radius),
                  u_thesis);
    }
  }
}

TEST(LongTubeReport, ThesisExternalLoadsLinear) {
  print_external("configs/thick_tube_linear.yaml", false, "table_3_3_tube_linear_computed.csv");
}

TEST(LongTubeReport, ThesisExternalLoadsNonlinear) {
  print_external("configs/thick_tube_nonlinear.yaml", true,
                 "table_3_4_tube_nonlinear_computed.csv");
  // The thesis's iterative method (3.3.3) on the same table, beside Table 3.4.
  const auto tube = tube_1d(scene_only("configs/thick_tube_nonlinear.yaml"), true);
  std::printf(
      "\nThesis iterative method (3.3.3), outer radial displacement (cm, inward positive)\n");
  for (double p : {2500.0, 6250.0, 11250.0, 15000.0}) {
    const auto it = reference::thesis_iterative_method(
        tube.inner_radius, tube.outer_radius, tube.poisson,
        [&](double e) { return tube.shear_modulus_at(e); }, 0.0, p);
    std::printf("%8.0f Ba: %.5f\n", p, -it.u_outer);
  }
}

}  // namespace
}  // namespace urosim::testing
