#include "solid/effects/prescribed_motion.hpp"

#include <algorithm>

#include "common/error.hpp"
#include "solid/effects/registry.hpp"

namespace urosim::solid {

PrescribedMotion::PrescribedMotion(const Node& node, const SolidModel& model) {
  const auto sets = node.texts("sets");
  const std::string comps = node.text("components");
  UROSIM_CHECK(!comps.empty() && comps.find_first_not_of("xyz") == std::string::npos,
               node.path_of("components"), ": '", comps,
               "' is not a set of components; accepted: letters of xyz (x, y, z, xy, ...)");
  velocity_ = node.quantity("velocity", Dim::velocity);
  node.done();
  for (const auto& s : sets)
    for (int n : find_node_set(model.mesh(), s, node.path_of("sets")))
      for (char c : comps)
        dofs_.push_back(3 * n + (c - 'x'));
  std::sort(dofs_.begin(), dofs_.end());
  dofs_.erase(std::unique(dofs_.begin(), dofs_.end()), dofs_.end());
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
