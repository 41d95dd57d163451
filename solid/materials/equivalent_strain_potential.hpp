#pragma once
/// The equivalent-strain wall (thesis 3.3.2) written as a strain-energy potential, so that the
/// tabulated wall is hyperelastic: no closed strain cycle creates work.
///
/// Why it exists: Eq 2.45 with G looked up from Eq 3.24 stores no energy (WallMaterial::
/// volumetric_bulk; tests/unit/solid/test_wall_energy.cpp). `bulk_strain: volumetric` removes
/// the large part of that surplus and keeps Eq 2.45; this law removes all of it. Its price, on the
/// quick ch5 scene at 6.4 kPa: the isochoric strain below reads a compressed wall's strain about
/// 1.4x the Green-Lagrange one Eq 3.24 uses (E_ii >= -1/2), the exponential table makes that ~10x
/// the modulus, and the lumen stops at 0.39 of its open area with no contact (Eq 2.45 with
/// volumetric bulk: contact at 0.8 s). Keeping K(eps) and adding its cross term instead (W = Phi
/// + K(eps) u(J)) stiffens a compressed element in shear by K'(eps) u(J), up to 100 G (measured on
/// a Green-Lagrange form, S = 2 G E_dev + ...: the lumen stops at 0.32).
///
/// So shear and volume each follow the table through their own strain:
///   W = Phi(I1b) + U(J),  dPhi/dI1b = G(eps) / 2,  U'(J) = K(eps_v) u'(J),
///   eps = sqrt(3/4 (I1b - 3)) / (1 + nu),  I1b = J^(-2/3) tr(F F^T): Eq 3.24 on the isochoric
///     invariant, equal to Eq 3.24 on the Green-Lagrange strain to second order (I1b - 3 =
///     2 e_dev : e_dev + O(e^3)), so a small-strain table means the same;
///   eps_v = |ln J| / 3, the strain of each axis in a pure volume change;
///   u'(J) = 3/2 (1 - J^(-2/3)), Eq 2.45's volumetric term; K = 2 G (1 + nu) / (3 (1 - 2 nu)).
/// Each part depends on one invariant alone, so W exists. The stress,
///   P = G(eps) J^(-2/3) (F - I1/3 F^-T) + K(eps_v) u'(J) cof F,
/// is a neo-Hookean wall whose shear modulus follows the table (Eq 2.45's deviatoric part to
/// second order in strain) with a bulk modulus that stiffens with the volume change as the table
/// stiffens with shear; at small strain it is Hooke's law, as Eq 2.45 is.
#include <algorithm>
#include <cmath>

#include "solid/materials/wall_material.hpp"
#include "solid/tet_kernels.hpp"

namespace urosim::solid {

/// First Piola stress of the potential at F; `modulus(eps)` returns G (Ba). Also returns eps, the
/// G used at eps and cof F (for the damping term).
template <typename ModulusFn>
inline Mat3 potential_piola(const Mat3& F, double nu, ModulusFn&& modulus, double& eps, double& g,
                            Mat3& cof) {
  cof.col(0) = F.col(1).cross(F.col(2));
  cof.col(1) = F.col(2).cross(F.col(0));
  cof.col(2) = F.col(0).cross(F.col(1));
  const double J = F.col(0).dot(cof.col(0));
  const double a = 1.0 / std::cbrt(J * J);  // J^(-2/3)
  const double i1 = F.squaredNorm();
  const double opn = 1.0 + nu;
  eps = std::sqrt(std::max(0.0, 0.75 * (a * i1 - 3.0))) / opn;
  g = modulus(eps);
  const double k = 2.0 * opn / (3.0 * (1.0 - 2.0 * nu)) * modulus(std::abs(std::log(J)) / 3.0);
  // F^-T = cof / J.
  return (g * a) * (F - (i1 / (3.0 * J)) * cof) + (1.5 * k * (1.0 - a)) * cof;
}

/// Cauchy stress (Ba) of the potential plus Eq 2.45's damping, for output: P F^T / J.
/// @param D  rate of deformation sym(Fdot F^-1) (1/s)
template <typename ModulusFn>
inline Mat3 potential_cauchy(const Mat3& F, const Mat3& D, double nu, double mu_bar,
                             ModulusFn&& modulus, double& eps, double& g) {
  const double J = F.determinant();
  Mat3 cof;
  return potential_piola(F, nu, modulus, eps, g, cof) * F.transpose() / J +
         (2.0 * mu_bar / std::cbrt(J * J)) * D;
}

/// Nodal forces of one element under the potential plus Eq 2.45's damping term (the same
/// J^(-2/3) 2 mu D as tet_forces, so both walls dissipate alike). Returns det F.
/// @post f[3 a + c] is component c of the force on node a
template <bool kDamped, typename ModulusFn>
inline double tet_forces_potential(const std::array<const double*, 4>& x,
                                   const std::array<const double*, 4>& v, const TetReference& ref,
                                   double nu, double mu_bar, ModulusFn&& modulus, double* f,
                                   double& eps_eq, double& g) {
  const Mat3 F = edge_matrix(x) * ref.dm_inv;
  Mat3 cof;
  Mat3 P = potential_piola(F, nu, modulus, eps_eq, g, cof);
  const double J = F.col(0).dot(cof.col(0));
  if constexpr (kDamped) {
    const Mat3 L = edge_matrix(v) * ref.dm_inv * cof.transpose() / J;
    P.noalias() += (mu_bar / std::cbrt(J * J)) * (L + L.transpose()) * cof;
  }
  write_node_forces(-ref.volume * P * ref.dm_inv.transpose(), f);
  return J;
}

}  // namespace urosim::solid
