#include "fluid/stencil_problem.hpp"

namespace urosim::fluid {

StencilRow stencil_row(const StencilProblem& p, const std::array<bool, 3>& periodic, int i, int j,
                       int k) {
  StencilRow row;
  const std::array<int, 3> idx{i, j, k};
  if (p.fixed && p.fixed(i, j, k)) {
    row.diagonal = 1;
    return row;
  }
  row.diagonal = p.shift;
  for (int d = 0; d < 3; ++d) {
    const double c = coupling(p, d);
    row.diagonal += 2 * c;
    for (int side = 0; side < 2; ++side) {
      std::array<int, 3> n = idx;
      n[d] += side == 0 ? -1 : 1;
      const bool beyond = side == 0 ? n[d] < p.extent.lo[d] : n[d] >= p.extent.hi[d];
      if (beyond && !periodic[d]) {
        row.diagonal += p.ghost(2 * d + side, i, j, k) == GhostRule::kDirichlet ? c : -c;
        continue;
      }
      if (beyond) n[d] = side == 0 ? p.extent.hi[d] - 1 : p.extent.lo[d];
      if (p.fixed && p.fixed(n[0], n[1], n[2])) continue;
      row.off[2 * d + side] = -c;
    }
  }
  return row;
}

bool is_singular(const StencilProblem& p, const std::array<bool, 3>& periodic, const Box& local,
                 MPI_Comm comm) {
  int anchored = p.shift != 0;
  if (!anchored)
    for_each_cell(local, [&](int i, int j, int k) {
      if (anchored) return;
      if (p.fixed && p.fixed(i, j, k)) anchored = 1;
      const std::array<int, 3> idx{i, j, k};
      for (int d = 0; d < 3 && !anchored; ++d)
        for (int side = 0; side < 2; ++side) {
          const bool edge = side == 0 ? idx[d] == p.extent.lo[d] : idx[d] == p.extent.hi[d] - 1;
          if (edge && !periodic[d] && p.ghost(2 * d + side, i, j, k) == GhostRule::kDirichlet)
            anchored = 1;
        }
    });
  int any = 0;
  MPI_Allreduce(&anchored, &any, 1, MPI_INT, MPI_MAX, comm);
  return any == 0;
}

}  // namespace urosim::fluid
