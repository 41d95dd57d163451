#pragma once
/// The cell-centred fields written for ParaView: velocity (each component the mean of its two
/// faces), pressure, divergence, vorticity (central differences of the cell-centred velocity;
/// one-sided at the grid's non-periodic faces).
#include <array>

#include "fluid/navier_stokes.hpp"

namespace urosim::fluid {

struct DerivedFields {
  std::array<CellField, 3> velocity, vorticity;
  CellField divergence;
  explicit DerivedFields(const Box& box);
  /// From the step's state (ghosts filled). Collective (the vorticity exchanges ghosts).
  void compute(const NavierStokes& ns);
};

}  // namespace urosim::fluid
