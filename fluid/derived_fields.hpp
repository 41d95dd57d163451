#pragma once
/// The cell-centred fields written for ParaView: velocity (each component the mean of its two
/// faces), pressure, divergence, vorticity (central differences of the cell-centred velocity;
/// one-sided at the edges of the domain).
#include <array>

#include "fluid/navier_stokes.hpp"

namespace urosim::fluid {

struct DerivedFields {
  std::array<PatchField, 3> velocity, vorticity;
  PatchField divergence;
  explicit DerivedFields(const Decomposition& dec);
  /// From the step's state (ghosts filled). Collective (the vorticity exchanges ghosts).
  void compute(const NavierStokes& ns);

 private:
  GhostExchange exchange_;
};

}  // namespace urosim::fluid
