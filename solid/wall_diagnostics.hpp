#pragma once
/// Scalar results of the solid for summary.yaml, and the per-node and per-element output fields.
#include <map>
#include <string>
#include <vector>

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

/// Output fields: point "displacement"; cell "von_mises", "equivalent_strain", "shear_modulus".
struct WallFields {
  std::vector<double> displacement, von_mises, equivalent_strain, shear_modulus;
};
WallFields wall_fields(const SolidSolver& solver);

}  // namespace urosim::solid
