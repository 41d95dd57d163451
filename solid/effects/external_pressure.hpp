#pragma once
/// Description: a pressure on face sets of the wall. `follower` (default) acts on the deformed
/// faces along their current normals, one third of each face's force to each of its nodes
/// (Eq 2.46). `radial_nodal_forces` is the thesis's variant of chapter 3 (Eqs 3.12-3.23): a dead
/// force p x area_per_node on every node of the set, aimed at the axis, with no axial component.
/// A positive pressure pushes on the solid (into it); on a lumen face set it inflates the tube.
///
/// Usage:
///   - external_pressure: {sets: [outer], pressure: 2500 Ba}
///   - external_pressure: {sets: [outer], pressure: 2500 Ba, variant: radial_nodal_forces,
///                         area_per_node: 0.008 cm2, axis_point: [0, 0, 0], axis_direction: [0, 0,
///                         1]}
///   ramp: 0.01 s raises the load linearly from zero (default 0: applied at once).
#include <array>
#include <vector>

#include "solid/effects/solid_effect.hpp"

namespace urosim::solid {

class ExternalPressure final : public SolidEffect {
 public:
  ExternalPressure(const Node& node, const SolidModel& model);
  std::string label() const override { return "external_pressure"; }
  unsigned hooks() const override { return kExternalForce; }
  void add_forces(const SolidState& state, double t, double load_factor,
                  std::span<double> f) override;

  double pressure() const { return pressure_; }

 private:
  double pressure_ = 0;
  double ramp_ = 0;
  bool follower_ = true;
  std::vector<std::array<int, 3>> faces_;  // follower
  std::vector<int> nodes_;                 // radial variant
  std::vector<double> node_force_;         // radial variant: 3 per node at full load
};

}  // namespace urosim::solid
