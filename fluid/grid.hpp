#pragma once
/// The fluid's uniform Cartesian box and its staggered (MAC) unknowns (thesis Eqs 2.10-2.13):
/// pressure at cell centres; velocity component d on the faces normal to d, face i of
/// direction d at lower_d + i h_d (the lower face of cell i). A non-periodic direction has one
/// face more than cells; a periodic one wraps face N onto face 0.
#include <array>

#include "fluid/box.hpp"
#include "fluid/decomposition.hpp"

namespace urosim::fluid {

struct Grid {
  std::array<int, 3> cells{1, 1, 1};
  std::array<double, 3> lower{0, 0, 0}, upper{1, 1, 1};
  std::array<bool, 3> periodic{false, false, false};

  double h(int d) const { return (upper[d] - lower[d]) / cells[d]; }
  std::array<double, 3> spacing() const { return {h(0), h(1), h(2)}; }
  double cell_volume() const { return h(0) * h(1) * h(2); }
  long num_cells() const { return static_cast<long>(cells[0]) * cells[1] * cells[2]; }
  /// Cell-centre coordinate of index i in direction d; face coordinate of index i.
  double centre(int d, int i) const { return lower[d] + (i + 0.5) * h(d); }
  double face(int d, int i) const { return lower[d] + i * h(d); }
  /// The global index box of the cells, and of the faces normal to d.
  Box cell_extent() const { return {{0, 0, 0}, cells}; }
  Box face_extent(int d) const {
    Box b = cell_extent();
    if (!periodic[d]) b.hi[d] += 1;
    return b;
  }
};

/// The faces normal to d that a rank holds: those of its cells' lower faces, and the grid's
/// last face where its box touches the upper face of a non-periodic direction.
inline Box face_box(const Grid& g, const Decomposition& dec, int d) {
  Box b = dec.local();
  if (!g.periodic[d] && dec.at_upper(d)) b.hi[d] += 1;
  return b;
}

}  // namespace urosim::fluid
