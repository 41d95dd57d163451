#pragma once
/// The cell-centred fields written for ParaView, computed a row at a time as the writer packs
/// them (nothing stored): velocity (each component the mean of its two faces), divergence,
/// vorticity (central differences of the face velocities brought to the cell centres;
/// one-sided at the edges of the domain).
#include <array>
#include <vector>

#include "fluid/grid_writer.hpp"
#include "fluid/navier_stokes.hpp"

namespace urosim::fluid {

/// velocity, pressure, divergence, vorticity of ns's current state.
std::vector<GridField> derived_fields(const NavierStokes& ns);

/// The velocity at the centre of cell (i, j, k) of local patch q (cm/s).
std::array<double, 3> cell_velocity(const NavierStokes& ns, std::size_t q, int i, int j, int k);

}  // namespace urosim::fluid
