#pragma once
/// Scalar results of the solid for summary.yaml, and the per-node and per-element output fields.
#include <map>
#include <string>
#include <vector>

#include "common/summary.hpp"
#include "solid/solid_solver.hpp"

namespace urosim::solid {

/// Radial displacement of the outer surface in the middle 10% of the length (or the node layer
/// nearest to mid-length when none lies there), about the axis along z through the centre of the
/// mesh's bounding box (the generated tube's axis).
struct RadialDisplacement {
  double mean = 0, min = 0, max = 0;  ///< cm; negative is inward
  int nodes = 0;
};
RadialDisplacement outer_radial_displacement_mid(const TetMesh& mesh, std::span<const double> x);

/// All scalar results of the current state: outer_radial_displacement_mid (and _min, _max) when
/// the mesh has an "outer" node set, max_von_mises, max_equivalent_strain, kinetic_energy_final.
std::map<std::string, double> wall_results(const SolidSolver& solver);

/// The energy balance of the central-difference run so far (erg). Sign convention: every work is
/// the work done *on the nodes* by that force, so the balance reads
///   kinetic = injected + internal_work + external_work - damping_work,
/// with internal_work <= 0 (minus the strain energy stored and the energy the wall's material
/// damping dissipated) and damping_work >= 0 (removed by the mass-proportional damping). It holds
/// to round-off for any loads and damping; the reactions of constrained degrees of freedom are not
/// counted, so a prescribed motion's work shows up as imbalance.
struct EnergyBalance {
  double kinetic = 0;        ///< 1/2 v M v at the last half step, free dofs
  double injected = 0;       ///< kinetic energy set from outside (SolidSolver::set_velocities)
  double internal_work = 0;  ///< SolidState::internal_work
  double external_work = 0;  ///< SolidState::external_work
  double damping_work = 0;   ///< SolidState::damping_work
  /// kinetic - injected - internal_work - external_work + damping_work
  double imbalance = 0;
  /// |imbalance| / max(|external_work|, |internal_work|, injected, 1e-300)
  double imbalance_relative = 0;
};
EnergyBalance energy_balance(const SolidSolver& solver);
/// summary.yaml's `energy` section (kinetic, injected when not 0, internal_work, external_work,
/// damping_work, imbalance_relative), its definition, and results.energy_imbalance_relative.
void report_energy(const EnergyBalance& energy, Summary& summary);

/// Output fields: point "displacement"; cell "von_mises", "equivalent_strain", "shear_modulus".
struct WallFields {
  std::vector<double> displacement, von_mises, equivalent_strain, shear_modulus;
};
WallFields wall_fields(const SolidSolver& solver);

}  // namespace urosim::solid
