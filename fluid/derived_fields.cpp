#include "fluid/derived_fields.hpp"

namespace urosim::fluid {

DerivedFields::DerivedFields(const Decomposition& dec) : exchange_(dec, Centring::kCell, 1) {
  const auto cells = centred_boxes(dec, Centring::kCell);
  for (int d = 0; d < 3; ++d) {
    velocity[d] = PatchField(cells, 1);
    vorticity[d] = PatchField(cells, 0);
  }
  divergence = PatchField(cells, 0);
}

void DerivedFields::compute(const NavierStokes& ns) {
  const auto& u = ns.state().u;
  const Grid& g = ns.grid();
  const Decomposition& dec = ns.decomposition();
  for (std::size_t q = 0; q < divergence.size(); ++q) {
    const Box& box = divergence[q].box();
    for (int c = 0; c < 3; ++c)
      for_each_cell(box, [&](int i, int j, int k) {
        std::array<int, 3> up{i, j, k};
        up[c] += 1;
        velocity[c][q](i, j, k) = 0.5 * (u[c][q](i, j, k) + u[c][q](up[0], up[1], up[2]));
      });
    for_each_cell(box,
                  [&](int i, int j, int k) { divergence[q](i, j, k) = ns.divergence(q, i, j, k); });
  }
  for (auto& v : velocity)
    exchange_.fill(v);
  for (std::size_t q = 0; q < divergence.size(); ++q) {
    // d(velocity[c]) / dx_d at a cell: central, or one-sided beside the domain's edge.
    const auto derivative = [&](int c, int d, int i, int j, int k) {
      std::array<int, 3> lo{i, j, k}, hi{i, j, k};
      lo[d] -= 1;
      hi[d] += 1;
      double span = 2 * g.h(d);
      if (!dec.active(lo[0], lo[1], lo[2])) {
        lo[d] += 1;
        span -= g.h(d);
      }
      if (!dec.active(hi[0], hi[1], hi[2])) {
        hi[d] -= 1;
        span -= g.h(d);
      }
      if (span <= 0) return 0.0;
      return (velocity[c][q](hi[0], hi[1], hi[2]) - velocity[c][q](lo[0], lo[1], lo[2])) / span;
    };
    for_each_cell(divergence[q].box(), [&](int i, int j, int k) {
      vorticity[0][q](i, j, k) = derivative(2, 1, i, j, k) - derivative(1, 2, i, j, k);
      vorticity[1][q](i, j, k) = derivative(0, 2, i, j, k) - derivative(2, 0, i, j, k);
      vorticity[2][q](i, j, k) = derivative(1, 0, i, j, k) - derivative(0, 1, i, j, k);
    });
  }
}

}  // namespace urosim::fluid
