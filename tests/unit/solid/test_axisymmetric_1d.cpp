// The independent 1D finite-strain tube (tests/support/axisymmetric_tube_1d.hpp) checked against
// Lame, against itself (step halving, tabulated vs constant modulus, reference-configuration
// equilibrium) and in the direction dead loads must push it; and the shipped ureter table.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "solid/materials/wall_material.hpp"
#include "support/axisymmetric_tube_1d.hpp"

namespace {

using namespace urosim::reference;

constexpr double kRi = 0.2, kRo = 0.3, kNu = 0.35, kYoung = 50000;

Tube1D linear_tube() {
  Tube1D t;
  t.inner_radius = kRi;
  t.outer_radius = kRo;
  t.poisson = kNu;
  t.shear_modulus = kYoung / (2 * (1 + kNu));
  return t;
}

TubeLoad pressures(double pi, double po, bool dead = false) {
  TubeLoad l;
  l.inner_pressure = pi;
  l.outer_pressure = po;
  l.inner_dead = l.outer_dead = dead;
  return l;
}

double rel(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

TEST(Axisym1D, LameFormulasReproduceValidationCheck) {
  // validation.md: open ends -0.03375 cm, plane strain -0.02714 cm at the outer surface.
  EXPECT_NEAR(lame_open_ended(kRi, kRo, kYoung, kNu, 0, 2500, kRo), -0.03375, 5e-6);
  EXPECT_NEAR(lame_plane_strain(kRi, kRo, kYoung, kNu, 0, 2500, kRo), -0.02714, 5e-6);
}

TEST(Axisym1D, SmallStrainStressIsHooke) {
  // The E / (1 - 2 nu) reading of Eq 2.45 must reduce to Hooke's law: T = 2G e + lambda tr(e) I.
  const double g = 1000, er = 2e-7, et = -3e-7;
  const DiagonalStress s = eq245_stress(1 + er, 1 + et, g, kNu);
  const double lambda = 2 * g * kNu / (1 - 2 * kNu);
  EXPECT_NEAR(s.rr, 2 * g * er + lambda * (er + et), 1e-9);
  EXPECT_NEAR(s.tt, 2 * g * et + lambda * (er + et), 1e-9);
  EXPECT_NEAR(s.zz, lambda * (er + et), 1e-9);
  // Eq 3.24 on E = diag(e, 0, 0): sqrt((e^2 + e^2) / 2) / (1 + nu).
  const double e = 0.1;
  EXPECT_NEAR(equivalent_strain(std::sqrt(1 + 2 * e), 1.0, kNu), e / (1 + kNu), 1e-14);
}

TEST(Axisym1D, SmallLoadMatchesLamePlaneStrain) {
  const Tube1D tube = linear_tube();
  for (const auto& [pi, po] : {std::pair{1.0, 0.0}, std::pair{0.0, 1.0}}) {
    const TubeSolution s = solve_tube_1d(tube, pressures(pi, po));
    ASSERT_TRUE(s.converged) << s.failure;
    EXPECT_LT(rel(s.u_inner, lame_plane_strain(kRi, kRo, kYoung, kNu, pi, po, kRi)), 1e-4)
        << "Pi " << pi << " Po " << po;
    EXPECT_LT(rel(s.u_outer, lame_plane_strain(kRi, kRo, kYoung, kNu, pi, po, kRo)), 1e-4)
        << "Pi " << pi << " Po " << po;
  }
}

TEST(Axisym1D, HalvingTheStepChangesLittle) {
  Tube1D coarse = linear_tube(), fine = linear_tube();
  fine.steps = 2 * coarse.steps;
  for (const TubeLoad& load : {pressures(0, 6711, true), pressures(5000, 0, false)}) {
    const TubeSolution a = solve_tube_1d(coarse, load), b = solve_tube_1d(fine, load);
    ASSERT_TRUE(a.converged && b.converged) << a.failure << b.failure;
    EXPECT_LT(rel(a.u_inner, b.u_inner), 1e-9);
    EXPECT_LT(rel(a.u_outer, b.u_outer), 1e-9);
  }
}

TEST(Axisym1D, BoundaryTractionsHold) {
  const Tube1D tube = linear_tube();
  for (bool dead : {false, true}) {
    const double pi = 3000, po = 8000;
    const TubeSolution s = solve_tube_1d(tube, pressures(pi, po, dead));
    ASSERT_TRUE(s.converged) << s.failure;
    const TubeProfile& p = s.profile;
    const double fi = dead ? kRi / p.r.front() : 1.0, fo = dead ? kRo / p.r.back() : 1.0;
    EXPECT_NEAR(p.radial_stress.front(), -pi * fi, 1e-9 * po);
    EXPECT_NEAR(p.radial_stress.back(), -po * fo, 1e-9 * po);
  }
}

TEST(Axisym1D, ProfileSatisfiesReferenceEquilibrium) {
  // An independent statement of equilibrium: with first Piola components P_rR = lt T_rr and
  // P_tT = lr T_tt, d(P_rR)/dR + (P_rR - P_tT)/R = 0 in the reference configuration.
  const Tube1D tube = linear_tube();
  const TubeSolution s = solve_tube_1d(tube, pressures(0, 12000, true));
  ASSERT_TRUE(s.converged) << s.failure;
  const TubeProfile& p = s.profile;
  auto piola_r = [&](std::size_t k) { return p.r[k] / p.R[k] * p.radial_stress[k]; };
  double worst = 0;
  for (std::size_t k = 1; k + 1 < p.R.size(); ++k) {
    const double dp = (piola_r(k + 1) - piola_r(k - 1)) / (p.R[k + 1] - p.R[k - 1]);
    const double pt = p.radial_stretch[k] * p.hoop_stress[k];
    worst = std::max(worst, std::abs(dp + (piola_r(k) - pt) / p.R[k]));
  }
  // Central differences on h = 5e-5 cm: error ~ h^2 |P'''|, far below the 12000 Ba / 0.1 cm scale.
  EXPECT_LT(worst, 1e-5 * 12000 / (kRo - kRi));
}

TEST(Axisym1D, DeadAndFollowerLoadsDifferTheRightWay) {
  const Tube1D tube = linear_tube();
  // External: the dead load's Cauchy pressure P Ro / ro grows as the tube shrinks, so it pushes
  // further in; internal: P Ri / ri falls as the lumen opens, so it inflates less.
  const TubeSolution ext_f = solve_tube_1d(tube, pressures(0, 12000, false));
  const TubeSolution ext_d = solve_tube_1d(tube, pressures(0, 12000, true));
  // (Follower inflation has a limit point, between 6000 and 8000 Ba here: stay below it.)
  const TubeSolution int_f = solve_tube_1d(tube, pressures(4000, 0, false));
  const TubeSolution int_d = solve_tube_1d(tube, pressures(4000, 0, true));
  ASSERT_TRUE(ext_f.converged && ext_d.converged && int_f.converged && int_d.converged);
  EXPECT_LT(ext_d.u_outer, ext_f.u_outer);
  EXPECT_LT(ext_d.u_inner, ext_f.u_inner);
  EXPECT_GT(rel(ext_d.u_outer, ext_f.u_outer), 0.05);
  EXPECT_GT(int_f.u_inner, int_d.u_inner);
  EXPECT_GT(int_d.u_inner, 0);
  EXPECT_GT(rel(int_d.u_inner, int_f.u_inner), 0.05);
  // At a small load the two readings coincide to first order.
  const TubeSolution small_f = solve_tube_1d(tube, pressures(0, 1, false));
  const TubeSolution small_d = solve_tube_1d(tube, pressures(0, 1, true));
  EXPECT_LT(rel(small_d.u_outer, small_f.u_outer), 1e-4);
}

TEST(Axisym1D, ConstantModulusTableEqualsConstantG) {
  const Tube1D constant = linear_tube();
  Tube1D table = linear_tube();
  table.table_strain = {0.0, 0.3, 1.0};
  table.table_shear_modulus.assign(3, constant.shear_modulus);
  table.shear_modulus = 1;  // must be ignored
  for (const TubeLoad& load : {pressures(0, 9000, true), pressures(7000, 2000, false)}) {
    const TubeSolution a = solve_tube_1d(constant, load), b = solve_tube_1d(table, load);
    ASSERT_TRUE(a.converged && b.converged) << a.failure << b.failure;
    EXPECT_LT(rel(b.u_inner, a.u_inner), 1e-12);
    EXPECT_LT(rel(b.u_outer, a.u_outer), 1e-12);
  }
}

TEST(Axisym1D, ThesisIterativeMethodIsLameAtSmallLoad) {
  const double g = kYoung / (2 * (1 + kNu));
  const IterativeResult it = thesis_iterative_method(
      kRi, kRo, kNu, [&](double) { return g; }, 0, 1.0);
  EXPECT_LT(rel(it.u_outer, lame_open_ended(kRi, kRo, kYoung, kNu, 0, 1, kRo)), 1e-4);
  EXPECT_LT(rel(it.u_inner, lame_open_ended(kRi, kRo, kYoung, kNu, 0, 1, kRi)), 1e-4);
  EXPECT_FALSE(it.lumen_closed);
  // The accumulated radial strain is the wall's thickening under external pressure.
  EXPECT_GT(it.radial_strain, 0);
}

TEST(Axisym1D, SteepTableUnderHoopCompressionHasNoSmoothSolution) {
  // A secant G(eps_eq) rising e-fold every 0.02 of strain makes dT_rr/dlr negative under hoop
  // compression; the solver must say so rather than return a state with a jump in lr.
  Tube1D t = linear_tube();
  for (int i = 0; i <= 40; ++i) {
    const double e = 0.01 * i;
    t.table_strain.push_back(e);
    t.table_shear_modulus.push_back(20 * (e == 0 ? 50.0 : std::expm1(50 * e) / e));
  }
  const TubeSolution s = solve_tube_1d(t, pressures(0, 9000, true));
  EXPECT_FALSE(s.converged);
  EXPECT_NE(s.failure.find("monotonicity"), std::string::npos) << s.failure;
}

// The shipped table: softer than the linear wall at small loads, stiffer at 70 dyn per node, a
// smooth 1D equilibrium over the thesis's range (L.1330: to 130 dyn), as its header states.
TEST(Axisym1DUreterFung, ShippedTableBehavesAsCalibrated) {
  const std::string path = std::string(UROSIM_SOURCE_DIR) + "/configs/materials/ureter_fung.csv";
  std::ifstream in(path);
  if (!in) GTEST_SKIP() << "configs/materials/ureter_fung.csv not present";
  // The solver's own reader must accept it too.
  const auto loaded = urosim::solid::ShearModulusTable::from_csv(path);
  Tube1D nl = linear_tube();
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.find("equivalent_strain") == 0) continue;
    std::istringstream row(line);
    double e = 0, g = 0;
    char comma = 0;
    ASSERT_TRUE(row >> e >> comma >> g) << line;
    nl.table_strain.push_back(e);
    nl.table_shear_modulus.push_back(g);
  }
  ASSERT_GE(nl.table_strain.size(), 2u);
  EXPECT_EQ(loaded.strains().size(), nl.table_strain.size());
  const Tube1D lin = linear_tube();
  const double node_area = std::numbers::pi * 0.6 * 8 / 2024;
  auto u = [&](const Tube1D& t, double force) {
    const TubeSolution s = solve_tube_1d(t, pressures(0, force / node_area, true), 0, false);
    EXPECT_TRUE(s.converged) << force << " dyn: " << s.failure;
    return s.u_outer;
  };
  EXPECT_LT(u(nl, 20), 1.2 * u(lin, 20));  // clearly softer (u < 0: further in)
  EXPECT_GT(u(nl, 70), u(lin, 70));        // stiffer
  // The calibration keeps it smooth to 130 dyn; 125 leaves room for the CSV's rounding.
  EXPECT_TRUE(std::isfinite(u(nl, 125)));
}

}  // namespace
