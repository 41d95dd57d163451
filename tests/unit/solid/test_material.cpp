// Acceptance tests of the wall material (thesis Eq 2.45, Eq 3.24, errata.md chapter 2-3): the
// reference values here are computed from scratch, never through tet_kernels.hpp, so a wrong
// coefficient, exponent or strain tensor in the kernel makes them fail.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "solid/materials/wall_material.hpp"
#include "solid/tet_kernels.hpp"

namespace {

using urosim::InputError;
using urosim::solid::Mat3;
using urosim::solid::ShearModulusTable;
using urosim::solid::TetResponse;
using urosim::solid::Vec3;
using urosim::solid::WallMaterial;

// The thesis's linear wall (L.1859): E = 5 kPa, nu = 0.35.
constexpr double kYoung = 50000.0;  // Ba
constexpr double kNu = 0.35;
constexpr double kShear = kYoung / (2.0 * (1.0 + kNu));

// ---- Independent evaluation of the thesis's equations --------------------------------------

/// Eq 2.45 as printed, with the errata's volumetric coefficient E/(1 - 2 nu).
Mat3 thesis_stress(const Mat3& F, const Mat3& D, double E, double nu, double mu_bar) {
  const Mat3 I = Mat3::Identity();
  const double j23 = std::pow(std::abs(F.determinant()), 2.0 / 3.0);
  const Mat3 Ed = 0.5 * (F * F.transpose() / j23 - I);
  const Mat3 Es = I * ((j23 - 1.0) / 2.0);
  return E / (1.0 + nu) / j23 * Ed + E / (1.0 - 2.0 * nu) / j23 * Es + 2.0 * mu_bar / j23 * D;
}

/// Eq 3.24 on a strain tensor, component by component as printed.
double thesis_equivalent_strain(const Mat3& e, double nu) {
  const double e11 = e(0, 0), e22 = e(1, 1), e33 = e(2, 2);
  const double e12 = e(0, 1), e23 = e(1, 2), e31 = e(2, 0);
  const double sum = (e11 - e22) * (e11 - e22) + (e22 - e33) * (e22 - e33) +
                     (e11 - e33) * (e11 - e33) + 6.0 * (e12 * e12 + e23 * e23 + e31 * e31);
  return std::sqrt(sum / 2.0) / (1.0 + nu);
}

/// Green-Lagrange strain of Eq 3.25 (the tensor errata.md chooses for Eq 3.24).
Mat3 green_lagrange(const Mat3& F) {
  return 0.5 * (F.transpose() * F - Mat3::Identity());
}

// ---- One tetrahedron moved homogeneously ---------------------------------------------------

using Nodes = std::array<Vec3, 4>;

Nodes unit_tet(double scale) {
  return {Vec3(0, 0, 0), scale * Vec3(1, 0, 0), scale * Vec3(0, 1, 0), scale * Vec3(0, 0, 1)};
}

/// No face parallel to a coordinate plane and no right angles: a kernel that only works for the
/// unit tet (e.g. a transposed Dm^-1) fails here.
Nodes irregular_tet() {
  return {Vec3(0.11, -0.07, 0.03), Vec3(0.52, 0.04, -0.09), Vec3(0.18, 0.61, 0.12),
          Vec3(0.02, 0.21, 0.47)};
}

std::array<const double*, 4> ptrs(const Nodes& n) {
  return {n[0].data(), n[1].data(), n[2].data(), n[3].data()};
}

Nodes map(const Mat3& A, const Nodes& X) {
  Nodes y;
  for (int a = 0; a < 4; ++a)
    y[a] = A * X[a];
  return y;
}

/// Nodes at x = F X with velocities v = Fdot X; `modulus` receives eps_eq and returns G.
template <typename ModulusFn>
TetResponse respond(const Nodes& X, const Mat3& F, const Mat3& Fdot, double mu_bar,
                    ModulusFn&& modulus) {
  const Nodes x = map(F, X), v = map(Fdot, X);
  const auto ref = urosim::solid::make_reference(ptrs(X));
  return urosim::solid::tet_response(ptrs(x), ptrs(v), ref, kNu, mu_bar, modulus);
}

TetResponse respond(const Nodes& X, const Mat3& F) {
  return respond(X, F, Mat3::Zero(), 0.0, [](double) { return kShear; });
}

double max_abs(const Mat3& m) {
  return m.cwiseAbs().maxCoeff();
}

/// What a stress error is measured against: the stress itself, floored at 1e-2 E. The floor is
/// for stress-free states (the rigid rotation), where the kernel's F, recovered through Dm^-1,
/// carries ~1e-15 of roundoff that the bulk stiffness E/(1 - 2 nu) turns into ~1e-10 Ba.
double stress_scale(const Mat3& expected, double young) {
  return std::max(max_abs(expected), 1e-2 * young);
}

Mat3 rotation_30deg() {
  return Eigen::AngleAxisd(std::numbers::pi / 6.0, Vec3(1.0, -2.0, 0.7).normalized())
      .toRotationMatrix();
}

struct Case {
  const char* name;
  Mat3 F;
};

std::vector<Case> deformations() {
  const Mat3 triaxial = Vec3(1.05, 0.97, 1.02).asDiagonal();
  Mat3 shear = Mat3::Identity();
  shear(0, 1) = 0.1;
  const Mat3 uniaxial = Vec3(1.1, 1.0, 1.0).asDiagonal();
  Mat3 general;  // non-symmetric, every entry non-zero, det about 1.06
  general << 1.04, 0.07, -0.03, -0.05, 0.98, 0.06, 0.02, -0.04, 1.03;
  return {{"uniaxial", uniaxial},
          {"triaxial", triaxial},
          {"simple shear", shear},
          {"rotation 30 deg", rotation_30deg()},
          {"rotation * triaxial", rotation_30deg() * triaxial},
          {"rotation * general", rotation_30deg() * general}};
}

// Guards Eq 2.45 in the kernel, including its |det F|^(2/3) factors and E/(1 - 2 nu), against an
// evaluation written from scratch, on two tets so that the recovery of F from nodes is covered.
// Tolerance 1e-12 relative: both sides are a few dozen flops from the same F (the kernel's F is
// recovered through Dm^-1, errors ~1e-15); a wrong coefficient is an O(1) error. See
// stress_scale for the stress-free rotation.
TEST(MaterialLawEq245, StressMatchesIndependentEvaluation) {
  for (const Nodes& X : {unit_tet(0.3), irregular_tet()}) {
    for (const Case& c : deformations()) {
      const TetResponse r = respond(X, c.F);
      const Mat3 expected = thesis_stress(c.F, Mat3::Zero(), kYoung, kNu, 0.0);
      const double scale = stress_scale(expected, kYoung);
      EXPECT_LE(max_abs(r.cauchy - expected) / scale, 1e-12) << c.name;
      EXPECT_NEAR(r.J, c.F.determinant(), 1e-14) << c.name;
      EXPECT_LE((r.cauchy - r.cauchy.transpose()).norm() / scale, 1e-12) << c.name;
    }
  }
}

// Literal guards (values worked by hand from Eq 2.45 with E/(1 - 2 nu), E = 50000 Ba, nu = 0.35):
// they fail if both the kernel and the independent evaluation above drift together. Tolerance
// 0.01 Ba is the rounding of the quoted values; E/(1 + 2 nu) would give T11 ~ 2980 Ba.
TEST(MaterialLawEq245, LiteralUniaxialAndShearValues) {
  const TetResponse uni = respond(unit_tet(1.0), Vec3(1.1, 1.0, 1.0).asDiagonal());
  EXPECT_NEAR(uni.cauchy(0, 0), 7485.22, 0.01);
  EXPECT_NEAR(uni.cauchy(1, 1), 4060.42, 0.01);
  EXPECT_NEAR(uni.cauchy(2, 2), 4060.42, 0.01);
  EXPECT_NEAR(uni.cauchy(0, 1), 0.0, 1e-9);

  Mat3 shear = Mat3::Identity();
  shear(0, 1) = 0.1;
  const TetResponse s = respond(irregular_tet(), shear);
  EXPECT_NEAR(s.cauchy(0, 1), 1851.85, 0.01);
  EXPECT_NEAR(s.cauchy(1, 0), 1851.85, 0.01);
  EXPECT_NEAR(s.cauchy(0, 0), 185.19, 0.01);
  EXPECT_NEAR(s.cauchy(1, 1), 0.0, 1e-9);  // F F^T = I + gamma (e1e2 + e2e1) + gamma^2 e1e1
  EXPECT_NEAR(s.cauchy(2, 2), 0.0, 1e-9);
}

// Guards frame indifference of the law: a finite rigid rotation must give no stress and no force
// (a small-strain law would give ~ G (1 - cos 30) ~ 2500 Ba). 1e-9 Ba is ~1e5 roundoff units of
// E, far below any physical stress; forces are bounded by that stress times the largest face.
TEST(MaterialLawEq245, RigidRotationIsStressFree) {
  for (const Nodes& X : {unit_tet(1.0), irregular_tet()}) {
    const TetResponse r = respond(X, rotation_30deg());
    EXPECT_LE(max_abs(r.cauchy), 1e-9);
    for (int a = 0; a < 4; ++a)
      EXPECT_LE(r.force[a].norm(), 1e-9) << "node " << a;
    EXPECT_NEAR(r.eps_eq, 0.0, 1e-14);
  }
}

// Guards the damping term 2 mu J^(-2/3) D with D = sym(L), L = Fdot F^-1 (the rate of
// deformation, not Fdot itself and not the spin). With F = I and G = 0 nothing but the damping
// term is left (with G != 0 the roundoff of F would dominate the ~10 Ba viscous stress); then
// with F != I against the independent Eq 2.45. 1e-12 relative
// as above (L is recovered through two inverses, errors ~1e-15); the viscous part isolated by
// subtraction is ~100x smaller than the elastic one here, hence 1e-10 for it.
TEST(MaterialLawEq245, DampingTermIsRateOfDeformation) {
  const double mu_bar = 3.7;  // P
  Mat3 L;                     // 1/s, non-symmetric so that a missing sym() shows
  L << 0.8, -1.3, 0.4, 2.1, -0.5, 0.9, -0.7, 0.3, 1.6;
  for (const Nodes& X : {unit_tet(0.3), irregular_tet()}) {
    const TetResponse r0 = respond(X, Mat3::Identity(), L, mu_bar, [](double) { return 0.0; });
    const Mat3 expected0 = mu_bar * (L + L.transpose());
    EXPECT_LE(max_abs(r0.cauchy - expected0) / max_abs(expected0), 1e-12);

    const Mat3 F = deformations()[5].F;
    const Mat3 Fdot = L * F;  // so that Fdot F^-1 = L
    const TetResponse r = respond(X, F, Fdot, mu_bar, [](double) { return kShear; });
    const Mat3 D = 0.5 * (L + L.transpose());
    const Mat3 expected = thesis_stress(F, D, kYoung, kNu, mu_bar);
    const Mat3 elastic = thesis_stress(F, Mat3::Zero(), kYoung, kNu, 0.0);
    EXPECT_LE(max_abs(r.cauchy - expected) / max_abs(expected), 1e-12);
    const double j23 = std::pow(std::abs(F.determinant()), 2.0 / 3.0);
    const Mat3 viscous = r.cauchy - elastic;
    EXPECT_LE(max_abs(viscous - 2.0 * mu_bar / j23 * D) / max_abs(viscous), 1e-10);
  }
}

// Guards Eq 3.24's defining property (thesis L.1245: the multiaxial strain becomes the uniaxial
// one): a uniaxial-stress strain diag(e, -nu e, -nu e) has equivalent strain e, for the test's own
// formula, the kernel's, and the element's (with F chosen so its Green-Lagrange strain is that
// tensor). Exact up to roundoff: 1e-14 relative.
TEST(MaterialLawEq324, UniaxialIdentity) {
  for (const double e : {0.01, 0.1, 0.3}) {
    const Mat3 strain = Vec3(e, -kNu * e, -kNu * e).asDiagonal();
    EXPECT_NEAR(thesis_equivalent_strain(strain, kNu), e, 1e-14 * e);
    const Mat3 F = (Mat3::Identity() + 2.0 * strain).cwiseSqrt();  // diagonal: C = I + 2 E
    EXPECT_LE((green_lagrange(F) - strain).norm(), 1e-15);
    EXPECT_NEAR(urosim::solid::equivalent_strain(F, kNu), e, 1e-14 * e);
    EXPECT_NEAR(respond(irregular_tet(), F).eps_eq, e, 1e-13 * e);
  }
}

// Guards that the element evaluates Eq 3.24 on the Green-Lagrange strain (errata.md), hands that
// value to the modulus, and builds Eq 2.45 with the returned G (E = 2 G (1 + nu)). A kernel that
// used the small strain sym(F - I) would be off by ~5% here; one that ignored the returned G by
// the table's spread. 1e-12 relative as in the stress test.
TEST(MaterialLawEq324, TableModulusAtEquivalentStrain) {
  const ShearModulusTable table({0.0, 0.02, 0.05, 0.1, 0.3}, {1200.0, 1500.0, 2600.0, 7000.0, 4e4});
  for (const Nodes& X : {unit_tet(0.3), irregular_tet()}) {
    for (const Case& c : deformations()) {
      double seen = -1.0;
      bool clamped = false;
      const TetResponse r = respond(X, c.F, Mat3::Zero(), 0.0, [&](double eps) {
        seen = eps;
        return table(eps, clamped);
      });
      const double eps = thesis_equivalent_strain(green_lagrange(c.F), kNu);
      const double g = table(eps, clamped);
      EXPECT_FALSE(clamped) << c.name;
      EXPECT_NEAR(seen, eps, 1e-12 * std::max(eps, 1e-3)) << c.name;
      EXPECT_NEAR(r.eps_eq, eps, 1e-12 * std::max(eps, 1e-3)) << c.name;
      const Mat3 expected = thesis_stress(c.F, Mat3::Zero(), 2.0 * g * (1.0 + kNu), kNu, 0.0);
      const double scale = stress_scale(expected, 2.0 * g * (1.0 + kNu));
      EXPECT_LE(max_abs(r.cauchy - expected) / scale, 1e-12) << c.name;
    }
  }
}

// Guards that a flat table is the linear law (thesis 3.3.2 generalises 3.2): the same stress and
// forces as a constant G, also when every strain lies outside the table (clamped at both ends).
// 1e-12 relative; in practice the interpolation of equal values is exact.
TEST(MaterialLawEq324, ConstantTableReproducesLinearLaw) {
  const ShearModulusTable flat({0.0, 1.0}, {kShear, kShear});
  const ShearModulusTable above({0.5, 2.0}, {kShear, kShear});  // all these strains lie below it
  for (const Case& c : deformations()) {
    const TetResponse lin = respond(irregular_tet(), c.F);
    for (const ShearModulusTable* t : {&flat, &above}) {
      bool clamped = false;
      const TetResponse tab = respond(irregular_tet(), c.F, Mat3::Zero(), 0.0,
                                      [&](double eps) { return (*t)(eps, clamped); });
      const double scale = stress_scale(lin.cauchy, kYoung);
      EXPECT_LE(max_abs(tab.cauchy - lin.cauchy) / scale, 1e-12) << c.name;
      double fscale = 1e-2 * kYoung * 0.1;  // stress_scale's floor on a face of ~0.1 cm^2
      for (int a = 0; a < 4; ++a)
        fscale = std::max(fscale, lin.force[a].norm());
      for (int a = 0; a < 4; ++a)
        EXPECT_LE((tab.force[a] - lin.force[a]).norm() / fscale, 1e-12) << c.name;
      EXPECT_EQ(clamped, t == &above) << c.name;
    }
  }
}

// ---- ShearModulusTable ---------------------------------------------------------------------

// Guards the piecewise-linear lookup: exact at the knots, linear between (also in the first and
// last interval, where an off-by-one in the upper_bound search would show), clamped outside with
// the flag raised, and the flag never cleared so one flag can serve a whole element loop.
TEST(MaterialLawTable, InterpolatesAndClamps) {
  const ShearModulusTable t({0.01, 0.05, 0.1, 0.2}, {1000.0, 3000.0, 2000.0, 9000.0});
  bool clamped = false;
  EXPECT_DOUBLE_EQ(t(0.01, clamped), 1000.0);
  EXPECT_DOUBLE_EQ(t(0.05, clamped), 3000.0);
  EXPECT_DOUBLE_EQ(t(0.2, clamped), 9000.0);
  EXPECT_DOUBLE_EQ(t(0.02, clamped), 1500.0);
  EXPECT_DOUBLE_EQ(t(0.075, clamped), 2500.0);
  EXPECT_DOUBLE_EQ(t(0.19, clamped), 8300.0);
  EXPECT_FALSE(clamped);
  EXPECT_DOUBLE_EQ(t(0.0, clamped), 1000.0);
  EXPECT_TRUE(clamped);
  clamped = false;
  EXPECT_DOUBLE_EQ(t(0.5, clamped), 9000.0);
  EXPECT_TRUE(clamped);
  EXPECT_DOUBLE_EQ(t(0.05, clamped), 3000.0);
  EXPECT_TRUE(clamped) << "the flag is sticky";
  clamped = false;
  t(std::nan(""), clamped);
  EXPECT_TRUE(clamped) << "a NaN strain is outside the table";
  EXPECT_DOUBLE_EQ(t.max_modulus(), 9000.0);
  EXPECT_DOUBLE_EQ(t.min_modulus(), 1000.0);

  WallMaterial m;
  m.shear_modulus = 500.0;
  EXPECT_DOUBLE_EQ(m.max_shear_modulus(), 500.0);
  m.table = t;
  EXPECT_DOUBLE_EQ(m.max_shear_modulus(), 9000.0);  // the stable time step must see the stiffest
}

std::string error_of(auto&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no InputError>";
}

// Guards the constructor's checks: a bad table must stop the run at start, not produce a
// negative or infinite modulus mid-simulation.
TEST(MaterialLawTable, ConstructorRejectsBadTables) {
  using V = std::vector<double>;
  EXPECT_NE(error_of([] { ShearModulusTable({0.0}, {1.0}); }).find("at least 2 rows"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              ShearModulusTable({0.0, 0.1}, {1.0});
            }).find("2 strains but 1"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              ShearModulusTable(V{-0.1, 0.1}, V{1.0, 2.0});
            }).find(">= 0"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              ShearModulusTable(V{0.0, 0.1, 0.1}, V{1.0, 2.0, 3.0});
            }).find("row 3: equivalent strains must increase strictly (0.1 after 0.1)"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              ShearModulusTable(V{0.0, 0.1}, V{1.0, 0.0});
            }).find("> 0"),
            std::string::npos);
  EXPECT_EQ(error_of([] { ShearModulusTable(V{0.0, 0.1}, V{1.0, 2.0}); }), "<no InputError>");
}

class MaterialLawCsv : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::path(::testing::TempDir()) / "urosim_material" / info->name();
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path write(const std::string& name, const std::string& text) {
    const auto p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  std::filesystem::path dir_;
};

// Guards the accepted file syntax: comments (whole-line and trailing), blank lines, one header,
// spaces around cells, CRLF line ends, a leading '+'.
TEST_F(MaterialLawCsv, ParsesCommentsHeaderAndSpaces) {
  const auto p = write("ureter.csv",
                       "# secant shear modulus of the ureter wall (Yin et al.)\n"
                       "\n"
                       "equivalent_strain, shear_modulus_Ba\r\n"
                       "0.0, 1200\n"
                       "  0.05 ,1.5e3   # knee\n"
                       "\t0.1,\t+4000\r\n"
                       "# end\n");
  const ShearModulusTable t = ShearModulusTable::from_csv(p);
  EXPECT_EQ(t.strains(), (std::vector<double>{0.0, 0.05, 0.1}));
  EXPECT_EQ(t.moduli(), (std::vector<double>{1200.0, 1500.0, 4000.0}));
  bool clamped = false;
  EXPECT_DOUBLE_EQ(t(0.075, clamped), 2750.0);
}

// Guards the error message a user sees for the commonest table mistake: file and 1-based line
// (comments and blank lines counted), the offending and previous strain.
TEST_F(MaterialLawCsv, NonIncreasingStrainNamesFileAndLine) {
  const auto p = write("ureter.csv",
                       "# table\n"
                       "strain, G\n"
                       "0.0, 1000\n"
                       "\n"
                       "0.03, 1200\n"
                       "0.06, 1500\n"
                       "0.05, 1600\n");
  EXPECT_NE(error_of([&] {
              ShearModulusTable::from_csv(p);
            }).find("ureter.csv:7: equivalent strains must increase strictly (0.05 after 0.06)"),
            std::string::npos)
      << error_of([&] { ShearModulusTable::from_csv(p); });
}

TEST_F(MaterialLawCsv, MissingFile) {
  EXPECT_EQ(error_of([] { ShearModulusTable::from_csv("x.csv"); }),
            "material table 'x.csv' not found");
}

// Guards that a typo is an error naming the cell, not a silently truncated number (strtod-style
// "0.1x" -> 0.1), a header (a first row with a typo), or a second header.
TEST_F(MaterialLawCsv, BadNumbersAndShapes) {
  const auto bad = [&](const std::string& body) {
    return error_of([&] { ShearModulusTable::from_csv(write("t.csv", body)); });
  };
  EXPECT_NE(bad("0.0, 1000\n0.1x, 2000\n").find("t.csv:2: '0.1x' is not a number"),
            std::string::npos);
  EXPECT_NE(bad("0.0x, 1000\n0.1, 2000\n0.2, 3000\n").find("t.csv:1: '0.0x' is not a number"),
            std::string::npos);
  EXPECT_NE(bad("strain, G\n0.0, 1000\n0.1, abc\n").find("t.csv:3: 'abc' is not a number"),
            std::string::npos);
  EXPECT_NE(bad("0.0, 1000\nstrain, G\n").find("t.csv:2: 'strain' is not a number"),
            std::string::npos);
  EXPECT_NE(bad("0.0, 1000\n0.1, nan\n").find("t.csv:2: 'nan' is not a number"), std::string::npos);
  EXPECT_NE(bad("0.0, 1000\n0.1\n").find("t.csv:2: expected two comma-separated"),
            std::string::npos);
  EXPECT_NE(bad("0.0, 1000\n0.1, 2000, 3\n").find("t.csv:2: expected two comma-separated"),
            std::string::npos);
  EXPECT_NE(bad("0.0, 1000\n0.1, -5\n").find("t.csv:2: shear moduli must be > 0"),
            std::string::npos);
  EXPECT_NE(bad("-0.01, 1000\n0.1, 5\n").find("t.csv:1: equivalent strains must be >= 0"),
            std::string::npos);
  EXPECT_NE(bad("# only one row\n0.0, 1000\n").find("needs at least 2 rows, found 1"),
            std::string::npos);
}

}  // namespace
