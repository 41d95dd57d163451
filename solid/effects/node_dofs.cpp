#include "solid/effects/node_dofs.hpp"

#include <algorithm>

#include "common/error.hpp"
#include "solid/effects/registry.hpp"

namespace urosim::solid {

std::vector<int> read_node_dofs(const Node& node, const SolidModel& model,
                                const std::string& default_components) {
  const auto sets = node.texts("sets");
  UROSIM_CHECK(!sets.empty(), node.path_of("sets"), ": name at least one node set");
  std::string comps = default_components.empty() ? node.text("components")
                                                 : node.text("components", default_components);
  if (comps == "all") comps = "xyz";
  UROSIM_CHECK(!comps.empty() && comps.find_first_not_of("xyz") == std::string::npos,
               node.path_of("components"), ": '", comps,
               "' is not a set of components; accepted: all, or letters of xyz (x, y, z, xy, ...)");
  std::vector<int> dofs;
  for (const auto& s : sets)
    for (int n : find_node_set(model.mesh(), s, node.path_of("sets")))
      for (char c : comps)
        dofs.push_back(3 * n + (c - 'x'));
  std::sort(dofs.begin(), dofs.end());
  dofs.erase(std::unique(dofs.begin(), dofs.end()), dofs.end());
  return dofs;
}

}  // namespace urosim::solid
