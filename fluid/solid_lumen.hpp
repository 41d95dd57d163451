#pragma once
/// The solid's lumen seen from the fluid of a coupled run (coupler/lumen_outline.hpp): where its
/// ends open on the fluid's faces, so `region: lumen` puts the PUJ and UVJ pressures on the
/// urine alone and the ambient pressure on the rest of those faces (ARCHITECTURE.md, protocol 4).
#include <array>
#include <functional>

#include "coupler/lumen_outline.hpp"

namespace urosim::fluid {

/// Inside ring `ring`'s polygon (its nodes in order around, a star-shaped section), for points
/// within `reach` (cm) of its plane (Newell's normal through the nodes' centroid): the opening
/// of the lumen's end on a face the ring lies on. A ring tilted against the face still tests
/// the face's points by their projection along the ring's normal.
std::function<bool(const std::array<double, 3>&)> lumen_opening(
    const coupler::LumenOutline& outline, int ring, double reach);

}  // namespace urosim::fluid
