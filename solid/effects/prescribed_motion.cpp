#include "solid/effects/prescribed_motion.hpp"

#include "solid/effects/node_dofs.hpp"

namespace urosim::solid {

PrescribedMotion::PrescribedMotion(const Node& node, const SolidModel& model)
    : dofs_(read_node_dofs(node, model, "")), velocity_(node.quantity("velocity", Dim::velocity)) {
  node.done();
  for (int d : dofs_)
    x0_.push_back(model.mesh().x[d]);
}

void PrescribedMotion::constrain(std::span<double> per_node) const {
  for (int d : dofs_)
    per_node[d] = 0.0;
}

void PrescribedMotion::impose(std::span<double> x, std::span<double> v, double t) const {
  for (std::size_t k = 0; k < dofs_.size(); ++k) {
    x[dofs_[k]] = x0_[k] + velocity_ * t;
    v[dofs_[k]] = velocity_;
  }
}

}  // namespace urosim::solid
