#include "fluid/derived_fields.hpp"

namespace urosim::fluid {

std::array<double, 3> cell_velocity(const NavierStokes& ns, std::size_t q, int i, int j, int k) {
  const auto& u = ns.state().u;
  return {0.5 * (u[0][q](i, j, k) + u[0][q](i + 1, j, k)),
          0.5 * (u[1][q](i, j, k) + u[1][q](i, j + 1, k)),
          0.5 * (u[2][q](i, j, k) + u[2][q](i, j, k + 1))};
}

namespace {

// d(u_c) / dx_d at the centre of cell (i, j, k): u_c brought to the centres of the cell and its
// two neighbours along d (from the faces, ghosts included), then central differences, or
// one-sided where a neighbour is outside the domain.
double derivative(const NavierStokes& ns, std::size_t q, int c, int d, int i, int j, int k) {
  const auto& u = ns.state().u[c][q];
  const auto centred = [&](std::array<int, 3> at) {
    std::array<int, 3> up = at;
    up[c] += 1;
    return 0.5 * (u(at[0], at[1], at[2]) + u(up[0], up[1], up[2]));
  };
  const Decomposition& dec = ns.decomposition();
  const double h = ns.grid().h(d);
  std::array<int, 3> lo{i, j, k}, hi{i, j, k};
  lo[d] -= 1;
  hi[d] += 1;
  double span = 2 * h;
  if (!dec.active(lo[0], lo[1], lo[2])) {
    lo[d] += 1;
    span -= h;
  }
  if (!dec.active(hi[0], hi[1], hi[2])) {
    hi[d] -= 1;
    span -= h;
  }
  if (span <= 0) return 0.0;
  return (centred(hi) - centred(lo)) / span;
}

}  // namespace

std::vector<GridField> derived_fields(const NavierStokes& ns) {
  const auto row_of = [&ns](std::size_t q) { return ns.state().p[q].box(); };
  GridField::Row velocity = [&ns, row_of](std::size_t q, int j, int k, double* out) {
    const Box b = row_of(q);
    for (int i = b.lo[0]; i < b.hi[0]; ++i) {
      const auto v = cell_velocity(ns, q, i, j, k);
      out = std::copy(v.begin(), v.end(), out);
    }
  };
  GridField::Row divergence = [&ns, row_of](std::size_t q, int j, int k, double* out) {
    const Box b = row_of(q);
    for (int i = b.lo[0]; i < b.hi[0]; ++i)
      *out++ = ns.divergence(q, i, j, k);
  };
  GridField::Row vorticity = [&ns, row_of](std::size_t q, int j, int k, double* out) {
    const Box b = row_of(q);
    for (int i = b.lo[0]; i < b.hi[0]; ++i) {
      *out++ = derivative(ns, q, 2, 1, i, j, k) - derivative(ns, q, 1, 2, i, j, k);
      *out++ = derivative(ns, q, 0, 2, i, j, k) - derivative(ns, q, 2, 0, i, j, k);
      *out++ = derivative(ns, q, 1, 0, i, j, k) - derivative(ns, q, 0, 1, i, j, k);
    }
  };
  return {{"velocity", 3, nullptr, std::move(velocity)},
          GridField::scalar("pressure", ns.state().p),
          {"divergence", 1, nullptr, std::move(divergence)},
          {"vorticity", 3, nullptr, std::move(vorticity)}};
}

}  // namespace urosim::fluid
