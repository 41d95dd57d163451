#pragma once
/// The solid's one explicit table of effects (STYLE rule 2): name -> factory.
#include <memory>
#include <string>
#include <vector>

#include "common/scene.hpp"
#include "solid/effects/solid_effect.hpp"

namespace urosim::solid {

/// The effect names a scene may use under solid.effects.
std::vector<std::string> solid_effect_names();

/// Builds the effect `name` from its own YAML node (which it checks completely).
/// @throws InputError for an unknown name (listing the valid ones) or a bad key.
std::unique_ptr<SolidEffect> make_solid_effect(const std::string& name, const Node& node,
                                               const SolidModel& model);

/// A node set by name. @throws InputError naming `key` and the sets the mesh has.
const std::vector<int>& find_node_set(const TetMesh& mesh, const std::string& set,
                                      const std::string& key);
/// A face set by name. @throws InputError naming `key` and the face sets the mesh has.
const std::vector<std::array<int, 3>>& find_face_set(const TetMesh& mesh, const std::string& set,
                                                     const std::string& key);

}  // namespace urosim::solid
