#pragma once
/// The fluid's uniform Cartesian box and its staggered (MAC) unknowns (thesis Eqs 2.10-2.13):
/// pressure at cell centres; velocity component d on the faces normal to d, face i of
/// direction d at lower_d + i h_d (the lower face of cell i). A non-periodic direction has one
/// face more than cells; a periodic one wraps face N onto face 0.
#include <array>
#include <vector>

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

/// Where a field lives: at the cell centres, or on the faces normal to x, y or z.
enum class Centring { kCell = -1, kFaceX = 0, kFaceY = 1, kFaceZ = 2 };
inline Centring face_centring(int d) {
  return static_cast<Centring>(d);
}

/// The faces normal to d that a patch holds: its cells' lower faces, and its upper face too
/// where the cells beyond it are not in the domain (the grid's face, or a removed block), so
/// that every face of the domain has one owner.
inline Box face_box(const Decomposition& dec, const Box& patch, int d) {
  Box b = patch;
  std::array<int, 3> beyond = patch.lo;
  beyond[d] = patch.hi[d];
  if (!dec.active(beyond[0], beyond[1], beyond[2])) b.hi[d] += 1;
  return b;
}

/// The boxes a field of the centring holds on this rank (or, with `all`, on every rank, in
/// the decomposition's patch order).
inline std::vector<Box> centred_boxes(const Decomposition& dec, Centring c, bool all = false) {
  std::vector<Box> out;
  for (const Box& p : all ? dec.all_patches() : dec.patches())
    out.push_back(c == Centring::kCell ? p : face_box(dec, p, static_cast<int>(c)));
  return out;
}

}  // namespace urosim::fluid
