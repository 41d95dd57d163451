#include "solid/effects/fixed_nodes.hpp"

#include <algorithm>

#include "common/error.hpp"
#include "solid/effects/registry.hpp"

namespace urosim::solid {

FixedNodes::FixedNodes(const Node& node, const SolidModel& model) {
  const auto sets = node.texts("sets");
  UROSIM_CHECK(!sets.empty(), node.path_of("sets"), ": name at least one node set");
  std::string comps = node.text("components", "xyz");
  if (comps == "all") comps = "xyz";
  UROSIM_CHECK(!comps.empty() && comps.find_first_not_of("xyz") == std::string::npos,
               node.path_of("components"), ": '", comps,
               "' is not a set of components; accepted: all, or letters of xyz (x, y, z, xy, ...)");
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
