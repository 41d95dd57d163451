#pragma once
/// Which fluid rank holds a point: the fluid's sub-domains as boxes of cells of its uniform grid,
/// each with the rank that owns it. The fluid places its immersed-boundary points with it and
/// the coupler routes the solid's points with it, so the two never disagree about a point on a
/// sub-domain's edge: a point belongs to the cell floor((x - lower) / h) in each direction, and
/// that cell to exactly one box (or none: outside the grid, or in a removed block).
#include <array>
#include <vector>

namespace urosim {

struct OwnedBox {
  std::array<int, 3> lo{}, hi{};  ///< cells lo .. hi - 1 in each direction
  int rank = 0;
};

class Ownership {
 public:
  /// @throws InputError for a non-positive spacing or cell count, or boxes that overlap
  Ownership(std::array<double, 3> lower, std::array<double, 3> spacing, std::array<int, 3> cells,
            std::vector<OwnedBox> boxes);
  /// The owning rank, or -1.
  int owner(const std::array<double, 3>& x) const;
  /// The box that holds x (an index into the constructor's list), or -1.
  int box_of(const std::array<double, 3>& x) const;
  const std::vector<OwnedBox>& boxes() const { return boxes_; }
  const std::array<double, 3>& lower() const { return lower_; }
  const std::array<double, 3>& spacing() const { return spacing_; }
  const std::array<int, 3>& cells() const { return cells_; }

 private:
  std::array<double, 3> lower_, spacing_;
  std::array<int, 3> cells_;
  std::vector<OwnedBox> boxes_;
  // The boxes' edges cut the grid into a rectilinear lattice; each lattice cell lies in one box
  // or none: a binary search per direction finds a point's box.
  std::array<std::vector<int>, 3> cuts_;
  std::vector<int> lattice_;  // box index per lattice cell, x fastest; -1: none
};

}  // namespace urosim
