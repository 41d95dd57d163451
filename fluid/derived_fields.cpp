#include "fluid/derived_fields.hpp"

namespace urosim::fluid {

DerivedFields::DerivedFields(const Box& box)
    : velocity{CellField(box, 1), CellField(box, 1), CellField(box, 1)},
      vorticity{CellField(box, 0), CellField(box, 0), CellField(box, 0)},
      divergence(box, 0) {}

void DerivedFields::compute(const NavierStokes& ns) {
  const auto& u = ns.state().u;
  const Grid& g = ns.grid();
  const Box& box = velocity[0].box();
  for (int c = 0; c < 3; ++c)
    for_each_cell(box, [&](int i, int j, int k) {
      std::array<int, 3> up{i, j, k};
      up[c] += 1;
      velocity[c](i, j, k) = 0.5 * (u[c](i, j, k) + u[c](up[0], up[1], up[2]));
    });
  for_each_cell(box, [&](int i, int j, int k) { divergence(i, j, k) = ns.divergence(i, j, k); });
  for (auto& v : velocity)
    exchange_ghosts(v, ns.decomposition());
  // d(velocity[c]) / dx_d at a cell: central, or one-sided beside a non-periodic face.
  const auto derivative = [&](int c, int d, int i, int j, int k) {
    std::array<int, 3> lo{i, j, k}, hi{i, j, k};
    const std::array<int, 3> idx{i, j, k};
    double span = 2 * g.h(d);
    if (g.periodic[d] || idx[d] > 0)
      lo[d] -= 1;
    else
      span -= g.h(d);
    if (g.periodic[d] || idx[d] < g.cells[d] - 1)
      hi[d] += 1;
    else
      span -= g.h(d);
    if (span <= 0) return 0.0;
    return (velocity[c](hi[0], hi[1], hi[2]) - velocity[c](lo[0], lo[1], lo[2])) / span;
  };
  for_each_cell(box, [&](int i, int j, int k) {
    vorticity[0](i, j, k) = derivative(2, 1, i, j, k) - derivative(1, 2, i, j, k);
    vorticity[1](i, j, k) = derivative(0, 2, i, j, k) - derivative(2, 0, i, j, k);
    vorticity[2](i, j, k) = derivative(1, 0, i, j, k) - derivative(0, 1, i, j, k);
  });
}

}  // namespace urosim::fluid
