#include "fluid/wall_blocks.hpp"

#include <algorithm>
#include <cmath>

#include "fluid/solid_lumen.hpp"

namespace urosim::fluid {

namespace {

using InLumen = std::function<bool(const std::array<double, 3>&)>;

// The blocks the points' kernels reach (x: 3 per point) and those with a cell centre in a lumen
// within the points' box (a lumen lies inside its wall).
std::vector<std::array<int, 3>> blocks_around(const Grid& g, const std::array<int, 3>& size,
                                              const std::vector<double>& x,
                                              const std::vector<InLumen>& lumens, int support_cells,
                                              double margin) {
  std::array<int, 3> count{};
  for (int d = 0; d < 3; ++d)
    count[d] = (g.cells[d] + size[d] - 1) / size[d];
  std::vector<char> keep(static_cast<std::size_t>(count[0]) * count[1] * count[2], 0);
  auto flat = [&](int i, int j, int k) {
    return (static_cast<std::size_t>(k) * count[1] + j) * count[0] + i;
  };
  std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (std::size_t p = 0; 3 * p < x.size(); ++p) {
    std::array<int, 2> range[3];
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], x[3 * p + d]);
      hi[d] = std::max(hi[d], x[3 * p + d]);
      const double reach = support_cells * g.h(d) + margin;
      range[d] = {static_cast<int>(std::floor((x[3 * p + d] - reach - g.lower[d]) / g.h(d))),
                  static_cast<int>(std::floor((x[3 * p + d] + reach - g.lower[d]) / g.h(d)))};
      if (!g.periodic[d])
        range[d] = {std::max(range[d][0], 0), std::min(range[d][1], g.cells[d] - 1)};
    }
    // Cells -> blocks; a periodic direction wraps.
    auto block = [&](int d, int c) {
      if (g.periodic[d]) c = (c % g.cells[d] + g.cells[d]) % g.cells[d];
      return c / size[d];
    };
    for (int ck = range[2][0]; ck <= range[2][1]; ck += 1)
      for (int cj = range[1][0]; cj <= range[1][1]; cj += 1)
        for (int ci = range[0][0]; ci <= range[0][1]; ci += 1)
          keep[flat(block(0, ci), block(1, cj), block(2, ck))] = 1;
  }
  std::array<int, 2> cells[3];
  for (int d = 0; d < 3; ++d)
    cells[d] = {
        std::max(0, static_cast<int>(std::floor((lo[d] - g.lower[d]) / g.h(d)))),
        std::min(g.cells[d] - 1, static_cast<int>(std::floor((hi[d] - g.lower[d]) / g.h(d))))};
  for (int k = cells[2][0]; k <= cells[2][1]; ++k)
    for (int j = cells[1][0]; j <= cells[1][1]; ++j)
      for (int i = cells[0][0]; i <= cells[0][1]; ++i) {
        char& b = keep[flat(i / size[0], j / size[1], k / size[2])];
        if (b) continue;
        const std::array<double, 3> c{g.centre(0, i), g.centre(1, j), g.centre(2, k)};
        for (const InLumen& in : lumens)
          if (in(c)) {
            b = 1;
            break;
          }
      }
  std::vector<std::array<int, 3>> active;
  for (int k = 0; k < count[2]; ++k)
    for (int j = 0; j < count[1]; ++j)
      for (int i = 0; i < count[0]; ++i)
        if (keep[flat(i, j, k)]) active.push_back({i, j, k});
  return active;
}

}  // namespace

std::vector<std::array<int, 3>> blocks_around_walls(const Grid& g, const std::array<int, 3>& size,
                                                    const std::vector<Wall>& walls,
                                                    int support_cells, double margin) {
  std::vector<double> x;
  std::vector<InLumen> lumens;
  for (const Wall& w : walls) {
    const auto& p = w.reference().points.x;
    x.insert(x.end(), p.begin(), p.end());
    lumens.push_back(
        [&w](const std::array<double, 3>& c) { return geometry::in_lumen(w.shape(), c); });
  }
  return blocks_around(g, size, x, lumens, support_cells, margin);
}

std::vector<std::array<int, 3>> blocks_around_lumen(const Grid& g, const std::array<int, 3>& size,
                                                    const coupler::LumenOutline& lumen,
                                                    int support_cells, double margin) {
  // Each ring's polygon, within a ring spacing (to its farther neighbour) of its plane.
  std::vector<std::array<double, 3>> centre(lumen.rings);
  for (int r = 0; r < lumen.rings; ++r) {
    centre[r] = {0, 0, 0};
    for (int j = 0; j < lumen.columns; ++j)
      for (int d = 0; d < 3; ++d)
        centre[r][d] += lumen.node(r, j)[d] / lumen.columns;
  }
  const auto gap = [&](int a, int b) {
    double s = 0;
    for (int d = 0; d < 3; ++d)
      s += (centre[a][d] - centre[b][d]) * (centre[a][d] - centre[b][d]);
    return std::sqrt(s);
  };
  std::vector<InLumen> lumens;
  for (int r = 0; r < lumen.rings; ++r) {
    const double reach =
        std::max(r > 0 ? gap(r, r - 1) : 0.0, r + 1 < lumen.rings ? gap(r, r + 1) : 0.0);
    lumens.push_back(lumen_opening(lumen, r, reach));
  }
  return blocks_around(g, size, lumen.points, lumens, support_cells, margin);
}

}  // namespace urosim::fluid
