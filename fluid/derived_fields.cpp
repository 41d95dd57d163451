#include "fluid/derived_fields.hpp"

namespace urosim::fluid {

DerivedFields::DerivedFields(const Decomposition& dec) {
  const auto cells = centred_boxes(dec, Centring::kCell);
  for (auto& f : scratch_)
    f = PatchField(cells, 0);
}

std::vector<GridField> DerivedFields::fields(const NavierStokes& ns) {
  const std::vector<const PatchField*> three{&scratch_[0], &scratch_[1], &scratch_[2]};
  return {{"velocity", three, [this, &ns] { velocity(ns); }},
          {"pressure", {&ns.state().p}, {}},
          {"divergence", {&scratch_[0]}, [this, &ns] { divergence(ns); }},
          {"vorticity", three, [this, &ns] { vorticity(ns); }}};
}

void DerivedFields::velocity(const NavierStokes& ns) {
  const auto& u = ns.state().u;
  for (int c = 0; c < 3; ++c)
    for (std::size_t q = 0; q < scratch_[c].size(); ++q)
      for_each_cell(scratch_[c][q].box(), [&](int i, int j, int k) {
        std::array<int, 3> up{i, j, k};
        up[c] += 1;
        scratch_[c][q](i, j, k) = 0.5 * (u[c][q](i, j, k) + u[c][q](up[0], up[1], up[2]));
      });
}

void DerivedFields::divergence(const NavierStokes& ns) {
  for (std::size_t q = 0; q < scratch_[0].size(); ++q)
    for_each_cell(scratch_[0][q].box(), [&](int i, int j, int k) {
      scratch_[0][q](i, j, k) = ns.divergence(q, i, j, k);
    });
}

void DerivedFields::vorticity(const NavierStokes& ns) {
  const auto& u = ns.state().u;
  const Grid& g = ns.grid();
  const Decomposition& dec = ns.decomposition();
  for (std::size_t q = 0; q < scratch_[0].size(); ++q) {
    // d(u_c) / dx_d at a cell centre: u_c brought to the centres of the cell and its two
    // neighbours along d (from the faces, ghosts included), then central differences, or
    // one-sided where a neighbour is outside the domain.
    const auto centred = [&](int c, std::array<int, 3> at) {
      std::array<int, 3> up = at;
      up[c] += 1;
      return 0.5 * (u[c][q](at[0], at[1], at[2]) + u[c][q](up[0], up[1], up[2]));
    };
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
      return (centred(c, hi) - centred(c, lo)) / span;
    };
    for_each_cell(scratch_[0][q].box(), [&](int i, int j, int k) {
      scratch_[0][q](i, j, k) = derivative(2, 1, i, j, k) - derivative(1, 2, i, j, k);
      scratch_[1][q](i, j, k) = derivative(0, 2, i, j, k) - derivative(2, 0, i, j, k);
      scratch_[2][q](i, j, k) = derivative(1, 0, i, j, k) - derivative(0, 1, i, j, k);
    });
  }
}

}  // namespace urosim::fluid
