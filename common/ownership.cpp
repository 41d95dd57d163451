#include "common/ownership.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace urosim {

Ownership::Ownership(std::array<double, 3> lower, std::array<double, 3> spacing,
                     std::array<int, 3> cells, std::vector<OwnedBox> boxes)
    : lower_(lower), spacing_(spacing), cells_(cells), boxes_(std::move(boxes)) {
  for (int d = 0; d < 3; ++d) {
    UROSIM_CHECK(spacing[d] > 0 && cells[d] > 0, "ownership: cell size ", spacing[d],
                 " cm and count ", cells[d], " in direction ", "xyz"[d], " must be > 0");
    cuts_[d] = {0, cells[d]};
    for (const OwnedBox& b : boxes_) {
      cuts_[d].push_back(std::clamp(b.lo[d], 0, cells[d]));
      cuts_[d].push_back(std::clamp(b.hi[d], 0, cells[d]));
    }
    std::sort(cuts_[d].begin(), cuts_[d].end());
    cuts_[d].erase(std::unique(cuts_[d].begin(), cuts_[d].end()), cuts_[d].end());
  }
  const std::array<std::size_t, 3> n{cuts_[0].size() - 1, cuts_[1].size() - 1, cuts_[2].size() - 1};
  lattice_.assign(n[0] * n[1] * n[2], -1);
  for (std::size_t b = 0; b < boxes_.size(); ++b) {
    std::array<std::size_t, 3> from{}, to{};
    for (int d = 0; d < 3; ++d) {
      from[d] = std::lower_bound(cuts_[d].begin(), cuts_[d].end(),
                                 std::clamp(boxes_[b].lo[d], 0, cells[d])) -
                cuts_[d].begin();
      to[d] = std::lower_bound(cuts_[d].begin(), cuts_[d].end(),
                               std::clamp(boxes_[b].hi[d], 0, cells[d])) -
              cuts_[d].begin();
    }
    for (std::size_t k = from[2]; k < to[2]; ++k)
      for (std::size_t j = from[1]; j < to[1]; ++j)
        for (std::size_t i = from[0]; i < to[0]; ++i) {
          int& slot = lattice_[(k * n[1] + j) * n[0] + i];
          UROSIM_CHECK(slot < 0, "ownership: boxes ", slot, " and ", b, " overlap");
          slot = static_cast<int>(b);
        }
  }
}

int Ownership::box_of(const std::array<double, 3>& x) const {
  std::array<std::size_t, 3> at{};
  for (int d = 0; d < 3; ++d) {
    const double r = (x[d] - lower_[d]) / spacing_[d];
    if (!(r >= 0 && r < cells_[d])) return -1;  // NaN too
    const int cell = static_cast<int>(std::floor(r));
    at[d] = std::upper_bound(cuts_[d].begin(), cuts_[d].end(), cell) - cuts_[d].begin() - 1;
  }
  const std::size_t nx = cuts_[0].size() - 1, ny = cuts_[1].size() - 1;
  return lattice_[(at[2] * ny + at[1]) * nx + at[0]];
}

int Ownership::owner(const std::array<double, 3>& x) const {
  const int b = box_of(x);
  return b < 0 ? -1 : boxes_[b].rank;
}

}  // namespace urosim
