#pragma once
/// The degrees of freedom an effect acts on: the nodes of named sets times chosen components,
/// read from the effect's keys `sets` and `components` (letters of xyz, or all).
#include <string>
#include <vector>

#include "common/scene.hpp"
#include "solid/solid_model.hpp"

namespace urosim::solid {

/// Sorted, unique dofs 3 * node + component. `components` falls back to `default_components`
/// when the key is absent (empty: the key is required).
/// @throws InputError naming the key for an unknown set or component letter.
std::vector<int> read_node_dofs(const Node& node, const SolidModel& model,
                                const std::string& default_components);

}  // namespace urosim::solid
