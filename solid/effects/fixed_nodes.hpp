#pragma once
/// Description: holds chosen components of the nodes of named sets at their reference position.
///
/// Usage:
///   - fixed_nodes: {sets: [end_lo, end_hi], components: xyz}   # or x, y, z, xy, ...
#include <vector>

#include "solid/effects/solid_effect.hpp"

namespace urosim::solid {

class FixedNodes final : public SolidEffect {
 public:
  FixedNodes(const Node& node, const SolidModel& model);
  std::string label() const override { return "fixed_nodes"; }
  unsigned hooks() const override { return kConstraint; }
  void constrain(std::span<double> per_node) const override;
  void impose(std::span<double> x, std::span<double> v, double t) const override;

 private:
  std::vector<int> dofs_;   // 3 * node + component, sorted
  std::vector<double> x0_;  // reference value of each dof
};

}  // namespace urosim::solid
