#pragma once
/// Description: moves chosen components of the nodes of named sets at a constant velocity from
/// their reference position, x = X + v t (displacement control, as the single-element tests of
/// thesis Figs 3.7-3.10 displace a node).
///
/// Usage:
///   - prescribed_motion: {sets: [n4], components: z, velocity: 0.02 cm/s}
#include <vector>

#include "solid/effects/solid_effect.hpp"

namespace urosim::solid {

class PrescribedMotion final : public SolidEffect {
 public:
  PrescribedMotion(const Node& node, const SolidModel& model);
  std::string label() const override { return "prescribed_motion"; }
  unsigned hooks() const override { return kConstraint; }
  void constrain(std::span<double> per_node) const override;
  void impose(std::span<double> x, std::span<double> v, double t) const override;

 private:
  std::vector<int> dofs_;
  std::vector<double> x0_;
  double velocity_ = 0;
};

}  // namespace urosim::solid
