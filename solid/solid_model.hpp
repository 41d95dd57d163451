#pragma once
/// The discretised wall: mesh, element references, lumped masses, material, and the one element
/// loop that turns positions and velocities into internal nodal forces (thesis 2.3.2).
#include <span>
#include <vector>

#include "solid/materials/wall_material.hpp"
#include "solid/mesh.hpp"
#include "solid/tet_kernels.hpp"

namespace urosim::solid {

/// Per-element figures of the last force evaluation (fields, diagnostics, the clamp count).
struct ElementStats {
  std::vector<double> eps_eq;         ///< equivalent strain, Eq 3.24
  std::vector<double> shear_modulus;  ///< G used (Ba)
  long clamped = 0;                   ///< elements outside the table in the last evaluation
  int min_J_element = -1;             ///< the element with the smallest det F
  double min_J = 1;
};

class SolidModel {
 public:
  /// @pre check_mesh(mesh) passed (positive volumes)
  SolidModel(TetMesh mesh, WallMaterial material);

  const TetMesh& mesh() const { return mesh_; }
  const WallMaterial& material() const { return material_; }
  int num_nodes() const { return mesh_.num_nodes(); }
  int num_tets() const { return mesh_.num_tets(); }
  /// Lumped nodal masses (g): a quarter of each element's mass to each of its nodes.
  std::span<const double> mass() const { return mass_; }
  /// The lumped masses of the material's density, before any mass scaling (g).
  std::span<const double> reference_mass() const {
    return reference_mass_.empty() ? std::span<const double>(mass_) : reference_mass_;
  }

  /// Internal forces (dyn, 3 per node; the force the wall exerts on its nodes) at positions x and
  /// velocities v. Deterministic for any thread count: elements write their own slots, then each
  /// node sums its elements in a fixed order.
  void internal_forces(std::span<const double> x, std::span<const double> v, std::span<double> f,
                       ElementStats& stats) const;

  /// Per-element output figures at x, v (for fields and results, not for stepping).
  struct ElementFields {
    std::vector<double> von_mises, eps_eq, shear_modulus;  ///< Ba, -, Ba
  };
  ElementFields element_fields(std::span<const double> x, std::span<const double> v) const;

  /// Stable explicit time step (s): smallest altitude over the dilatational wave speed
  /// sqrt((lambda + 2G)/rho) with the largest G the law can use, reduced for the damping of the
  /// highest mode (central difference: omega dt <= 2 (sqrt(1 + xi^2) - xi)). Eq 2.48 as printed
  /// uses lambda + 2G/3 and is ~20% too permissive (errata.md). `mass_damping` is the
  /// mass-proportional coefficient (1/s) of dynamic relaxation, 0 otherwise.
  double stable_time_step(double mass_damping = 0.0) const {
    return stable_time_step(mass_damping, material_.max_shear_modulus());
  }
  /// The same limit for a wall whose stiffest element has shear modulus G (every element's own
  /// density once masses are scaled).
  double stable_time_step(double mass_damping, double shear_modulus) const;
  /// The limit of one element of smallest altitude h (cm), shear modulus G (Ba) and density rho
  /// (g/cm^3; the material's when omitted).
  double stable_time_step_of(double h, double mass_damping, double shear_modulus,
                             double rho = 0.0) const;
  /// The limit of element e at shear modulus G, with its own altitude and density.
  double element_time_step(int e, double mass_damping, double shear_modulus) const {
    return stable_time_step_of(altitude_[e], mass_damping, shear_modulus, mass_density(e));
  }

  /// 2 / element_time_step(e, 0, G) in closed form, for the step control's loop over every
  /// element each step. With s = 4 / (rho_e h_e^2) and M the P-wave modulus, omega^2 = M s and
  /// xi = mu omega / M, so 2 / dt = omega (sqrt(1 + xi^2) + xi) = sqrt(s (M + mu^2 s)) + mu s.
  double element_rate(int e, double shear_modulus) const {
    const double s = wave_factor_[e], mu = material_.damping;
    return std::sqrt(s * (p_wave_per_g_ * shear_modulus + mu * mu * s)) + mu * s;
  }

  /// Element e's density (g/cm^3): the material's, times its mass-scaling factor.
  double mass_density(int e) const {
    return material_.density * (density_factor_.empty() ? 1.0 : density_factor_[e]);
  }

  /// What selective mass scaling added.
  struct MassScaling {
    int elements = 0;                ///< elements whose density was raised
    double added_mass_fraction = 0;  ///< added mass over the wall's mass
    double max_density_factor = 1;
  };
  /// Selective mass scaling (LS-DYNA's DT2MS, the practice of quasi-static explicit runs): raises
  /// the density of every element whose limit at shear modulus G (Ba) lies below dt (s) until it
  /// reaches dt, and rebuilds the lumped masses. Mass-proportional damping c (1/s) as in
  /// stable_time_step. Call before a solver is built on this model.
  MassScaling scale_masses(double dt, double mass_damping, double shear_modulus);
  double min_altitude() const { return min_altitude_; }
  /// Each element's smallest reference altitude (cm).
  std::span<const double> altitudes() const { return altitude_; }

 private:
  /// The stress law of a table wall (a linear wall is always kEq245).
  enum class Law { kEq245, kEq245VolumetricBulk, kPotential };
  template <bool kTable, bool kDamped, Law kLaw = Law::kEq245>
  void element_loop(std::span<const double> x, std::span<const double> v,
                    ElementStats& stats) const;

  TetMesh mesh_;
  WallMaterial material_;
  std::vector<TetReference> ref_;
  std::vector<double> mass_, reference_mass_;  // the latter only once masses are scaled
  std::vector<double> altitude_;
  std::vector<double> density_factor_;  // per element; empty without mass scaling
  std::vector<double> wave_factor_;     // per element: 4 / (rho h^2) (1 / (Ba s^2))
  double p_wave_per_g_ = 0;             // (lambda + 2 G) / G
  void update_wave_factors();
  double min_altitude_ = 0;
  // Node -> (element * 4 + local) slots, CSR; element forces live in element_force_.
  std::vector<int> node_slot_start_, node_slots_;
  mutable std::vector<double> element_force_;  // 12 per element
};

}  // namespace urosim::solid
