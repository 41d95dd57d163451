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
  /// The same limit for a wall whose stiffest element has shear modulus G.
  double stable_time_step(double mass_damping, double shear_modulus) const {
    return stable_time_step_of(min_altitude_, mass_damping, shear_modulus);
  }
  /// The limit of one element of smallest altitude h (cm) and shear modulus G (Ba).
  double stable_time_step_of(double h, double mass_damping, double shear_modulus) const;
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
  std::vector<double> mass_;
  std::vector<double> altitude_;
  double min_altitude_ = 0;
  // Node -> (element * 4 + local) slots, CSR; element forces live in element_force_.
  std::vector<int> node_slot_start_, node_slots_;
  mutable std::vector<double> element_force_;  // 12 per element
};

}  // namespace urosim::solid
