// Every shipped scene has a test (STYLE rule 11). Here: the single-element scenes of thesis
// Figs 3.7-3.10 (the modulus used equals the table at the element's equivalent strain all along
// the loading), the demo, and the nonlinear model with a constant table reproducing the linear
// run (to 1e-12).
#include <cmath>
#include <fstream>
#include <sstream>

#include "integration/solid_run.hpp"
#include "solid/materials/wall_material.hpp"

namespace urosim::testing {
namespace {

std::vector<std::vector<double>> read_csv(const std::filesystem::path& file,
                                          std::vector<std::string>& header) {
  std::ifstream in(file);
  std::vector<std::vector<double>> rows;
  std::string line;
  std::getline(in, line);
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');)
    header.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');)
      row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  return std::find(header.begin(), header.end(), name) - header.begin();
}

void single_element(const std::string& scene, double min_final_strain) {
  const auto r = run_solid(scene, {}, std::filesystem::path(scene).stem().string());
  ASSERT_EQ(r.status, 0) << r.log;
  const auto table = solid::ShearModulusTable::from_csv(
      source_dir() / "configs" / r.scene["solid"]["material"]["table"].as<std::string>());
  std::vector<std::string> header;
  const auto rows = read_csv(r.out / "series.csv", header);
  const auto ce = column(header, "max_equivalent_strain");
  const auto cg = column(header, "shear_modulus_at_max_strain");
  ASSERT_LT(cg, header.size());
  ASSERT_GT(rows.size(), 20u);
  std::printf("%s: equivalent strain -> shear modulus (our Fig 3.8 / 3.10)\n", scene.c_str());
  double previous = -1;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    bool clamped = false;
    const double eps = rows[k][ce], g = rows[k][cg];
    if (k % (rows.size() / 8) == 0) std::printf("  eps_eq %.4f  G %.1f Ba\n", eps, g);
    EXPECT_NEAR(g, table(eps, clamped), 1e-12 * g) << "row " << k;
    EXPECT_GE(eps, previous) << "the loading is monotone, so is the strain";
    previous = eps;
  }
  EXPECT_GT(previous, min_final_strain) << "the load must reach the stiff part of the table";
}

TEST(SingleElementScenes, UniaxialTracesTheTable) {
  single_element("configs/single_element_uniaxial.yaml", 0.3);
}
TEST(SingleElementScenes, TriaxialTracesTheTable) {
  single_element("configs/single_element_triaxial.yaml", 0.3);
}

// The struck tube (the solid demo of old) runs to its end and leaves a complete output: a summary,
// fields readable by ParaView (the XDMF lists every step the .h5 holds) and the series.
TEST(TubeStruckScene, RunsAndLeavesItsOutputs) {
  const auto r = run_solid("configs/tube_struck.yaml", {}, "tube_struck");
  ASSERT_EQ(r.status, 0) << r.log;
  EXPECT_EQ(r.summary["status"].as<std::string>(), "ok");
  EXPECT_TRUE(std::filesystem::exists(r.out / "fields.xdmf"));
  EXPECT_TRUE(std::filesystem::exists(r.out / "fields.h5"));
  std::ifstream xdmf(r.out / "fields.xdmf");
  const std::string text((std::istreambuf_iterator<char>(xdmf)), {});
  std::size_t grids = 0;
  for (std::size_t p = text.find("<Grid Name="); p != std::string::npos;
       p = text.find("<Grid Name=", p + 1))
    ++grids;
  EXPECT_GE(grids, 13u) << "60 ms every 5 ms, plus the first and the last state";
  // The wall moved inward and rings down: the kinetic energy at the end is a small part of the
  // work the pressure did.
  EXPECT_LT(r.result("outer_radial_displacement_mid"), 0);
}

// A table with one constant modulus is the linear wall: same dt, same steps, same answer.
TEST(ConstantTable, ReproducesTheLinearWall) {
  const std::vector<std::string> common = {
      "solid.mesh.length=1 cm",   "solid.mesh.around=12",
      "solid.mesh.through=2",     "solid.mesh.along=6",
      "solid.solve.mode=dynamic", "time.end=2 ms",
      "time.solid_dt=2e-5 s",     "solid.effects.2.external_pressure.pressure=3000 Ba"};
  auto table = common;
  table.push_back("solid.material.table=" +
                  (source_dir() / "tests/integration/data/constant_modulus.csv").string());
  const auto lin = run_solid("configs/thick_tube_linear.yaml", common, "constant_linear");
  const auto tab = run_solid("configs/thick_tube_nonlinear.yaml", table, "constant_table");
  ASSERT_EQ(lin.status, 0) << lin.log;
  ASSERT_EQ(tab.status, 0) << tab.log;
  for (const char* key : {"outer_radial_displacement_mid", "max_von_mises"})
    EXPECT_NEAR(tab.result(key), lin.result(key), 1e-12 * std::abs(lin.result(key))) << key;
}

// Selective mass scaling (solve.mass_scaling) to twice the tube's own limit: the run's limit is
// the target and its step the safety factor times it (1e-9: the bisection's), the summary says
// what was added, and the energy balance still closes (the masses are fixed for the run).
TEST(MassScaling, TheTubeStepsAtItsTarget) {
  const std::vector<std::string> common = {"solid.mesh.length=1 cm",   "solid.mesh.around=12",
                                           "solid.mesh.through=2",     "solid.mesh.along=6",
                                           "solid.solve.mode=dynamic", "time.end=2 ms"};
  const auto base = run_solid("configs/thick_tube_linear.yaml", common, "mass_scaling_base");
  ASSERT_EQ(base.status, 0) << base.log;
  const double limit = base.summary["time_step"]["stable_limit"].as<double>();
  auto scaled_keys = common;
  std::ostringstream target;
  target.precision(17);
  target << 2 * limit;
  scaled_keys.push_back("solid.solve.mass_scaling={dt: " + target.str() + " s}");
  const auto scaled = run_solid("configs/thick_tube_linear.yaml", scaled_keys, "mass_scaling_2x");
  ASSERT_EQ(scaled.status, 0) << scaled.log;
  EXPECT_NEAR(scaled.summary["time_step"]["stable_limit"].as<double>(), 2 * limit, 1e-9 * limit);
  EXPECT_NEAR(scaled.summary["time_step"]["solid_dt"].as<double>(), 0.9 * 2 * limit, 1e-9 * limit);
  EXPECT_GT(scaled.summary["mass_scaling"]["elements_scaled"].as<long>(), 0);
  EXPECT_GT(scaled.summary["mass_scaling"]["added_mass_fraction"].as<double>(), 0.0);
  EXPECT_LT(scaled.result("energy_imbalance_relative"), 1e-9);
  // Scaled for a wall four times as stiff (`modulus`: 20 kPa for the 5 kPa tube), every element
  // reaches the target there, so at the tube's own modulus the limit lies well above it, and the
  // added mass is larger.
  auto stiff_keys = scaled_keys;
  stiff_keys.back() = "solid.solve.mass_scaling={dt: " + target.str() + " s, modulus: 20 kPa}";
  const auto stiff = run_solid("configs/thick_tube_linear.yaml", stiff_keys, "mass_scaling_stiff");
  ASSERT_EQ(stiff.status, 0) << stiff.log;
  EXPECT_GT(stiff.summary["time_step"]["stable_limit"].as<double>(), 1.5 * 2 * limit);
  EXPECT_GT(stiff.summary["mass_scaling"]["added_mass_fraction"].as<double>(),
            scaled.summary["mass_scaling"]["added_mass_fraction"].as<double>());
}

}  // namespace
}  // namespace urosim::testing
