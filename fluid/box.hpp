#pragma once
/// An index box of cells, half-open: lo <= (i, j, k) < hi (AMReX's Box, without the centring).
#include <array>

namespace urosim::fluid {

struct Box {
  std::array<int, 3> lo{0, 0, 0}, hi{0, 0, 0};

  int size(int d) const { return hi[d] - lo[d]; }
  long num_cells() const { return static_cast<long>(size(0)) * size(1) * size(2); }
  bool empty() const { return size(0) <= 0 || size(1) <= 0 || size(2) <= 0; }
  /// The box grown by g cells on every side.
  Box grown(int g) const {
    return {{lo[0] - g, lo[1] - g, lo[2] - g}, {hi[0] + g, hi[1] + g, hi[2] + g}};
  }
  bool contains(int i, int j, int k) const {
    return i >= lo[0] && i < hi[0] && j >= lo[1] && j < hi[1] && k >= lo[2] && k < hi[2];
  }
};

/// Calls f(i, j, k) for every cell of b, x fastest (the storage order of CellField and hypre).
template <typename F>
void for_each_cell(const Box& b, F&& f) {
  for (int k = b.lo[2]; k < b.hi[2]; ++k)
    for (int j = b.lo[1]; j < b.hi[1]; ++j)
      for (int i = b.lo[0]; i < b.hi[0]; ++i)
        f(i, j, k);
}

}  // namespace urosim::fluid

namespace urosim::fluid {

/// The cells two boxes share (empty when they do not meet).
inline Box intersect(const Box& a, const Box& b) {
  Box c;
  for (int d = 0; d < 3; ++d) {
    c.lo[d] = a.lo[d] > b.lo[d] ? a.lo[d] : b.lo[d];
    c.hi[d] = a.hi[d] < b.hi[d] ? a.hi[d] : b.hi[d];
  }
  return c;
}

/// The box moved by s cells.
inline Box shifted(const Box& b, const std::array<int, 3>& s) {
  return {{b.lo[0] + s[0], b.lo[1] + s[1], b.lo[2] + s[2]},
          {b.hi[0] + s[0], b.hi[1] + s[1], b.hi[2] + s[2]}};
}

}  // namespace urosim::fluid
