#pragma once
/// The cell-centred fields written for ParaView, made one at a time into one scratch of three
/// cell fields (24 bytes a cell, whatever is written): velocity (each component the mean of
/// its two faces), divergence, vorticity (central differences of the face velocities brought to
/// the cell centres; one-sided at the edges of the domain).
#include <array>
#include <vector>

#include "fluid/grid_writer.hpp"
#include "fluid/navier_stokes.hpp"

namespace urosim::fluid {

class DerivedFields {
 public:
  explicit DerivedFields(const Decomposition& dec);
  /// velocity, pressure, divergence, vorticity; each derived one filled as the writer reaches it.
  std::vector<GridField> fields(const NavierStokes& ns);
  /// The cell-centred velocity (into the scratch).
  void velocity(const NavierStokes& ns);
  const std::array<PatchField, 3>& scratch() const { return scratch_; }

 private:
  void divergence(const NavierStokes& ns);
  void vorticity(const NavierStokes& ns);
  std::array<PatchField, 3> scratch_;
};

}  // namespace urosim::fluid
