#pragma once
/// Per-tetrahedron point kernels of the explicit solid (thesis 2.3.2): pure functions of one
/// element's nodes, called by the one element loop in internal_forces.cpp (STYLE rule 5).
#include <Eigen/Dense>
#include <array>
#include <cmath>

namespace urosim::solid {

using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;

/// What an element keeps from its reference configuration.
struct TetReference {
  Mat3 dm_inv;    ///< inverse of the reference edge matrix [X1-X0, X2-X0, X3-X0]
  double volume;  ///< reference volume (cm^3)
};

/// Edge matrix [x1-x0, x2-x0, x3-x0] of four points (3 doubles each).
inline Mat3 edge_matrix(const std::array<const double*, 4>& p) {
  Mat3 d;
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c)
      d(c, a) = p[a + 1][c] - p[0][c];
  return d;
}

inline TetReference make_reference(const std::array<const double*, 4>& X) {
  const Mat3 dm = edge_matrix(X);
  return {dm.inverse(), dm.determinant() / 6.0};
}

/// Equivalent (von Mises) strain of Eq 3.24 from the Green-Lagrange strain of Eq 3.25
/// (errata.md: the thesis leaves the strain tensor open). Uniaxial stress gives the axial strain.
inline double equivalent_strain(const Mat3& F, double nu) {
  const Mat3 e = 0.5 * (F.transpose() * F - Mat3::Identity());
  const double d12 = e(0, 0) - e(1, 1), d23 = e(1, 1) - e(2, 2), d13 = e(0, 0) - e(2, 2);
  const double shear = e(0, 1) * e(0, 1) + e(1, 2) * e(1, 2) + e(2, 0) * e(2, 0);
  return std::sqrt(0.5 * (d12 * d12 + d23 * d23 + d13 * d13 + 6.0 * shear)) / (1.0 + nu);
}

/// The strain a table wall's bulk modulus is looked up at under `bulk_strain: volumetric`: the
/// strain of each axis in a pure volume change (Eq 3.24 gives 0 there). See WallMaterial.
inline double volumetric_strain(double J) {
  return std::abs(std::log(J)) / 3.0;
}

/// Cauchy stress of the modified Hooke law, Eq 2.45, with the volumetric coefficient E/(1 - 2 nu)
/// (errata.md: the printed 1 + 2 nu breaks small-strain consistency). E = 2 G (1 + nu); the bulk
/// term takes E of `g_bulk` (G itself as printed, or G at volumetric_strain(J)).
/// @param D  rate of deformation sym(Fdot F^-1) (1/s); mu_bar the damping viscosity (P)
inline Mat3 cauchy_stress(const Mat3& F, const Mat3& D, double G, double g_bulk, double nu,
                          double mu_bar) {
  const double J = F.determinant();
  const double j23 = std::cbrt(std::abs(J) * std::abs(J));  // |det F|^(2/3)
  const double inv_j23 = 1.0 / j23;
  const Mat3 Ed = 0.5 * (F * F.transpose() * inv_j23 - Mat3::Identity());
  const double es = 0.5 * (j23 - 1.0);
  const double two_g = 2.0 * G;                                         // E / (1 + nu)
  const double three_k = 2.0 * g_bulk * (1.0 + nu) / (1.0 - 2.0 * nu);  // E / (1 - 2 nu)
  Mat3 T = two_g * Ed + 2.0 * mu_bar * D;
  T.diagonal().array() += three_k * es;
  return inv_j23 * T;
}

inline Mat3 cauchy_stress(const Mat3& F, const Mat3& D, double G, double nu, double mu_bar) {
  return cauchy_stress(F, D, G, G, nu, mu_bar);
}

/// Everything the element loop needs from one tetrahedron in one step.
struct TetResponse {
  std::array<Vec3, 4> force;  ///< internal force on each node (dyn), -V0 P grad N
  double eps_eq;              ///< Eq 3.24
  double J;                   ///< det F; <= 0 means the element has inverted
  Mat3 cauchy;                ///< Ba
};

/// The internal nodal forces of one element (Eq 2.46: one third of each face traction per node,
/// which for a linear tetrahedron equals -v T grad N_a). `modulus(eps_eq)` returns G; with
/// `volumetric_bulk` the bulk term's G is modulus(volumetric_strain(J)), looked up first.
template <typename ModulusFn>
inline TetResponse tet_response(const std::array<const double*, 4>& x,
                                const std::array<const double*, 4>& v, const TetReference& ref,
                                double nu, double mu_bar, ModulusFn&& modulus,
                                bool volumetric_bulk = false) {
  TetResponse r;
  const Mat3 F = edge_matrix(x) * ref.dm_inv;
  const Mat3 Finv = F.inverse();
  r.J = F.determinant();
  r.eps_eq = equivalent_strain(F, nu);
  Mat3 D = Mat3::Zero();
  if (mu_bar != 0.0) {
    const Mat3 L = edge_matrix(v) * ref.dm_inv * Finv;
    D = 0.5 * (L + L.transpose());
  }
  const double g_bulk = volumetric_bulk ? modulus(volumetric_strain(r.J)) : 0.0;
  const double G = modulus(r.eps_eq);
  r.cauchy = cauchy_stress(F, D, G, volumetric_bulk ? g_bulk : G, nu, mu_bar);
  // First Piola P = J T F^-T; nodal forces [f1 f2 f3] = -V0 P Dm^-T, f0 = -(f1 + f2 + f3).
  const Mat3 f = -ref.volume * r.J * r.cauchy * Finv.transpose() * ref.dm_inv.transpose();
  r.force[1] = f.col(0);
  r.force[2] = f.col(1);
  r.force[3] = f.col(2);
  r.force[0] = -(r.force[1] + r.force[2] + r.force[3]);
  return r;
}

/// Nodes 1-3 take the columns of f123 = -V0 P Dm^-T, node 0 minus their sum (f[3 a + c]).
inline void write_node_forces(const Mat3& f123, double* f) {
  for (int c = 0; c < 3; ++c) {
    f[3 + c] = f123(c, 0);
    f[6 + c] = f123(c, 1);
    f[9 + c] = f123(c, 2);
    f[c] = -(f123(c, 0) + f123(c, 1) + f123(c, 2));
  }
}

/// The element loop's fast path: the same nodal forces as tet_response, from the first Piola
/// stress written with the cofactor cof F = J F^-T, which needs no inverse and no F F^T:
///   P = T cof F = a [G a J F + (3K e_s - G) cof F + 2 mu D cof F],  a = |J|^(-2/3),
///   e_s = (|J|^(2/3) - 1) / 2,  D = sym(Fdot cof F^T / J)        (Eq 2.45 times cof F)
/// `kStrain` computes Eq 3.24 (needed by a modulus table); otherwise eps_eq is left at 0.
/// `kVolumetricBulk`: K from modulus(volumetric_strain(J)), looked up before G.
/// @post f[3 a + c] is component c of the force on node a; returns det F.
template <bool kDamped, bool kStrain, bool kVolumetricBulk = false, typename ModulusFn>
inline double tet_forces(const std::array<const double*, 4>& x,
                         const std::array<const double*, 4>& v, const TetReference& ref, double nu,
                         double mu_bar, ModulusFn&& modulus, double* f, double& eps_eq) {
  const Mat3 F = edge_matrix(x) * ref.dm_inv;
  Mat3 cof;
  cof.col(0) = F.col(1).cross(F.col(2));
  cof.col(1) = F.col(2).cross(F.col(0));
  cof.col(2) = F.col(0).cross(F.col(1));
  const double J = F.col(0).dot(cof.col(0));
  eps_eq = 0;
  if constexpr (kStrain) eps_eq = equivalent_strain(F, nu);
  double g_bulk = 0;
  if constexpr (kVolumetricBulk) g_bulk = modulus(volumetric_strain(J));
  const double G = modulus(eps_eq);
  if constexpr (!kVolumetricBulk) g_bulk = G;
  const double a = 1.0 / std::cbrt(J * J);
  const double three_k = 2.0 * g_bulk * (1.0 + nu) / (1.0 - 2.0 * nu);
  const double es = 0.5 * (1.0 / a - 1.0);
  Mat3 P = (G * a * J) * F + (three_k * es - G) * cof;
  if constexpr (kDamped) {
    const Mat3 Fdot = edge_matrix(v) * ref.dm_inv;
    const Mat3 L = (1.0 / J) * (Fdot * cof.transpose());
    P.noalias() += mu_bar * ((L + L.transpose()) * cof);
  }
  write_node_forces((-ref.volume * a) * P * ref.dm_inv.transpose(), f);
  return J;
}

/// von Mises equivalent stress of a Cauchy stress.
inline double von_mises(const Mat3& s) {
  const double a = s(0, 0) - s(1, 1), b = s(1, 1) - s(2, 2), c = s(2, 2) - s(0, 0);
  return std::sqrt(0.5 * (a * a + b * b + c * c) +
                   3.0 * (s(0, 1) * s(0, 1) + s(1, 2) * s(1, 2) + s(2, 0) * s(2, 0)));
}

}  // namespace urosim::solid
