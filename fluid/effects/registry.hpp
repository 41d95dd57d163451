#pragma once
/// The fluid's one explicit table of effects (STYLE rule 2): name -> factory. An effect the
/// scene does not name under fluid.effects is never built: no points, no forcing loop.
#include <filesystem>
#include <string>
#include <vector>

#include "common/scene.hpp"
#include "fluid/effects/wall.hpp"
#include "fluid/grid.hpp"

namespace urosim::fluid {

/// The names a scene may use under fluid.effects.
std::vector<std::string> fluid_effect_names();

/// Builds the wall `name` (rigid_wall, prescribed_wall) from its node, which it checks
/// completely.
/// @param retraction  the global retraction (cm), fluid.immersed_boundary's
/// @throws InputError naming the key for an unknown name, a bad key, a spacing above the cell.
/// @param base_dir    the scene's folder: relative files (a ureter's centre line) are read
///                    from it
Wall make_wall_effect(const std::string& name, const Node& node, const Grid& grid,
                      double retraction, const std::filesystem::path& base_dir = {});

}  // namespace urosim::fluid
