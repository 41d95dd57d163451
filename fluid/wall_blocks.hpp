#pragma once
/// The reduced domain derived from the walls (thesis 4.3, "removing the unused blocks"): the
/// blocks a wall's kernels reach and the blocks its lumen fills, nothing else. A block is kept
/// when some cell of it lies within `support_cells` cells plus `margin` of a point (each axis
/// apart: the kernel's box, not a ball), or when one of its cell centres lies in a lumen. A
/// moving wall counts at its reference surface, its largest radius, and its lumen at that
/// radius: the surface only moves inward from there (wall.hpp), so every later position's
/// kernels and lumen are inside what is kept. A coupled solid's wall counts at its points at
/// t_0 and its lumen between its rings (coupler/lumen_outline.hpp); where it may dilate
/// beyond them, `margin` says how far.
#include <array>
#include <functional>
#include <vector>

#include "coupler/lumen_outline.hpp"
#include "fluid/effects/wall.hpp"
#include "fluid/grid.hpp"

namespace urosim::fluid {

/// @param size           block size in cells
/// @param support_cells  the kernel's reach in cells (delta_ghosts(kernel) + 1 for the
///                       retraction)
/// @param margin         cm beyond it
/// @returns the active blocks in lexicographic order (x fastest)
std::vector<std::array<int, 3>> blocks_around_walls(const Grid& grid,
                                                    const std::array<int, 3>& size,
                                                    const std::vector<Wall>& walls,
                                                    int support_cells, double margin);

/// The same for a coupled solid's lumen: its points at t_0, and inside it, a cell centre inside
/// a ring's polygon within a ring spacing of that ring's plane.
std::vector<std::array<int, 3>> blocks_around_lumen(const Grid& grid,
                                                    const std::array<int, 3>& size,
                                                    const coupler::LumenOutline& lumen,
                                                    int support_cells, double margin);

}  // namespace urosim::fluid
