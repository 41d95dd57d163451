#include "solid/effects/fixed_nodes.hpp"

#include "solid/effects/node_dofs.hpp"

namespace urosim::solid {

FixedNodes::FixedNodes(const Node& node, const SolidModel& model)
    : dofs_(read_node_dofs(node, model, "xyz")) {
  node.done();
  for (int d : dofs_)
    x0_.push_back(model.mesh().x[d]);
}

void FixedNodes::constrain(std::span<double> per_node) const {
  for (int d : dofs_)
    per_node[d] = 0.0;
}

void FixedNodes::impose(std::span<double> x, std::span<double> v, double) const {
  for (std::size_t k = 0; k < dofs_.size(); ++k) {
    x[dofs_[k]] = x0_[k];
    v[dofs_[k]] = 0.0;
  }
}

}  // namespace urosim::solid
