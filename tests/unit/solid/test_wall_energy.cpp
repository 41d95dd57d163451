// Whether a table wall stores energy: the work of closed strain cycles for Eq 2.45 as printed (K
// follows the shear strain), for Eq 2.45 with K following the volume change (bulk_strain:
// volumetric, the ch5 scenes' wall) and for the potential (equivalent_strain_potential.hpp);
// the potential's small-strain limit and objectivity.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "solid/materials/equivalent_strain_potential.hpp"

namespace urosim::solid {
namespace {

constexpr double kNu = 0.35;

// The shipped wall's law (configs/materials/ureter_fung.csv): Fung's uniaxial T = beta (exp(alpha
// eps) - 1) as a secant G, rows every 0.0025 to 0.4.
ShearModulusTable fung_table() {
  constexpr double alpha = 24.5122, beta = 183.776;
  std::vector<double> eps, g;
  for (int k = 0; k <= 160; ++k) {
    const double e = 0.0025 * k;
    eps.push_back(e);
    g.push_back(e == 0 ? alpha * beta / (2 * (1 + kNu))
                       : beta * (std::exp(alpha * e) - 1) / (2 * (1 + kNu) * e));
  }
  return {eps, g};
}

Mat3 potential(const ShearModulusTable& t, const Mat3& F) {
  double eps = 0, g = 0;
  bool clamped = false;
  Mat3 cof;
  return potential_piola(
      F, kNu, [&](double s) { return t(s, clamped); }, eps, g, cof);
}

// Eq 2.45 with G(Eq 3.24), the first Piola stress J T F^-T of tet_kernels.hpp.
Mat3 eq_2_45(const ShearModulusTable& t, const Mat3& F) {
  bool clamped = false;
  const double G = t(equivalent_strain(F, kNu), clamped);
  return F.determinant() * cauchy_stress(F, Mat3::Zero(), G, kNu, 0.0) * F.inverse().transpose();
}

// Eq 2.45 with K at the volume change's strain (tet_forces<..., kVolumetricBulk>).
Mat3 eq_2_45_volumetric_bulk(const ShearModulusTable& t, const Mat3& F) {
  bool clamped = false;
  const double J = F.determinant();
  const double G = t(equivalent_strain(F, kNu), clamped);
  const double g_bulk = t(volumetric_strain(J), clamped);
  return J * cauchy_stress(F, Mat3::Zero(), G, g_bulk, kNu, 0.0) * F.inverse().transpose();
}

// The same with the bulk modulus held at G(0)'s: only the shear modulus follows the table.
Mat3 eq_2_45_fixed_bulk(const ShearModulusTable& t, const Mat3& F) {
  bool clamped = false;
  const double G = t(equivalent_strain(F, kNu), clamped), G0 = t.moduli().front();
  const double J = F.determinant(), j23 = std::cbrt(J * J);
  Mat3 T = cauchy_stress(F, Mat3::Zero(), G, kNu, 0.0);
  // Eq 2.45's volumetric part is 3K e_s / J^(2/3) with 3K = 2G(1 + nu) / (1 - 2 nu).
  T.diagonal().array() += 2 * (G0 - G) * (1 + kNu) / (1 - 2 * kNu) * 0.5 * (j23 - 1) / j23;
  return J * T * F.inverse().transpose();
}

// Work P : dF around the ellipse F = I + a (cos th A + sin th B) (midpoint rule), over the largest
// |P : (F - I)| on it (the elastic work scale).
template <typename Law>
double cycle_work_ratio(Law&& piola, const Mat3& A, const Mat3& B, double a) {
  constexpr int n = 4000;
  double work = 0, scale = 0;
  for (int i = 0; i < n; ++i) {
    const double th = 2 * M_PI * (i + 0.5) / n, dth = 2 * M_PI / n;
    const Mat3 F = Mat3::Identity() + a * (std::cos(th) * A + std::sin(th) * B);
    const Mat3 dF = a * (-std::sin(th) * A + std::cos(th) * B) * dth;
    const Mat3 P = piola(F);
    work += (P.array() * dF.array()).sum();
    scale = std::max(scale, std::abs((P.array() * (F - Mat3::Identity()).array()).sum()));
  }
  return work / scale;
}

// A hyperelastic law does no net work on any closed path. 1e-4 bounds the midpoint rule's error:
// the bulk term jumps where the strain crosses a table row, so the error falls as 1/n (measured
// up to 1.6e-5 on 4000 steps, 3-4x less on 16000). Eq 2.45 with the table on the same paths: up to
// 0.25 at 20% strain (measured), the surplus a vibrating closed lumen feeds on; with its bulk
// modulus held fixed, under 0.003 (measured): the coupling of K to the shear strain is the cause.
// With K at the volume change's strain the rest is Eq 2.45's deviatoric term, whose G follows a
// Green-Lagrange measure while its stress is built on J^(-2/3) F F^T: measured up to 0.002 at
// 20% strain and 0.021 at 30% (bounds 0.01 and 0.05).
TEST(WallEnergy, ClosedStrainCycles) {
  const auto table = fung_table();
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  double worst_eq_2_45 = 0, worst_fixed_bulk = 0, worst_volumetric_20 = 0, worst_volumetric_30 = 0;
  for (double a : {0.05, 0.1, 0.2, 0.3}) {
    for (int trial = 0; trial < 5; ++trial) {
      Mat3 A, B;
      for (int k = 0; k < 9; ++k) {
        A(k / 3, k % 3) = normal(rng);
        B(k / 3, k % 3) = normal(rng);
      }
      A /= A.norm();
      B /= B.norm();
      const double w =
          cycle_work_ratio([&](const Mat3& F) { return potential(table, F); }, A, B, a);
      EXPECT_LT(std::abs(w), 1e-4) << "strain " << a << ", path " << trial;
      worst_eq_2_45 = std::max(
          worst_eq_2_45,
          std::abs(cycle_work_ratio([&](const Mat3& F) { return eq_2_45(table, F); }, A, B, a)));
      const double vol = std::abs(cycle_work_ratio(
          [&](const Mat3& F) { return eq_2_45_volumetric_bulk(table, F); }, A, B, a));
      (a <= 0.2 ? worst_volumetric_20 : worst_volumetric_30) =
          std::max(a <= 0.2 ? worst_volumetric_20 : worst_volumetric_30, vol);
      if (a <= 0.2)
        worst_fixed_bulk =
            std::max(worst_fixed_bulk,
                     std::abs(cycle_work_ratio(
                         [&](const Mat3& F) { return eq_2_45_fixed_bulk(table, F); }, A, B, a)));
    }
  }
  EXPECT_GT(worst_eq_2_45, 0.05);
  EXPECT_LT(worst_fixed_bulk, 0.005);
  EXPECT_LT(worst_volumetric_20, 0.01);
  EXPECT_LT(worst_volumetric_30, 0.05);
}

// At small strain the potential is Hooke's law with G(0) and K = 2 G (1 + nu) / (3 (1 - 2 nu)),
// as Eq 2.45 is: both differ from it by O(strain) relative, 1e-4 at strain 1e-6 with margin for
// the stiffness ratios (measured 1.6e-6 for the potential, 1.6e-5 for Eq 2.45).
TEST(WallEnergy, PotentialSmallStrainIsHookesLaw) {
  const auto table = fung_table();
  Mat3 e;
  e << 1.0, 0.3, -0.2, 0.3, -0.5, 0.7, -0.2, 0.7, 0.4;
  e *= 1e-6;
  const Mat3 F = Mat3::Identity() + e;
  const double G = table.moduli().front();
  const double K = 2 * G * (1 + kNu) / (3 * (1 - 2 * kNu));
  const Mat3 hooke =
      2 * G * (e - e.trace() / 3 * Mat3::Identity()) + K * e.trace() * Mat3::Identity();
  EXPECT_LT((potential(table, F) - hooke).norm(), 1e-4 * hooke.norm());
  EXPECT_LT((eq_2_45(table, F) - hooke).norm(), 1e-4 * hooke.norm());
}

// Objectivity: a rigid rotation after the deformation rotates P and leaves the strain alone.
TEST(WallEnergy, PotentialRotationRotatesTheStress) {
  const auto table = fung_table();
  Mat3 F;
  F << 1.2, 0.1, -0.05, 0.02, 0.85, 0.1, -0.1, 0.04, 0.95;
  const Mat3 Q = Eigen::AngleAxisd(0.9, Vec3(1, 2, -0.5).normalized()).toRotationMatrix();
  const Mat3 P = potential(table, F);
  EXPECT_LT((potential(table, Q * F) - Q * P).norm(), 1e-12 * P.norm());
}

}  // namespace
}  // namespace urosim::solid
