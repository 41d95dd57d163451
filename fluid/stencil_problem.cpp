#include "fluid/stencil_problem.hpp"

#include "common/error.hpp"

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
      if (p.exists && !p.exists(n[0], n[1], n[2])) {
        row.diagonal -= c;
        continue;
      }
      if (p.fixed && p.fixed(n[0], n[1], n[2])) continue;
      row.off[2 * d + side] = -c;
    }
  }
  return row;
}

void check_rows(const StencilProblem& p, const std::vector<Box>& local, MPI_Comm comm) {
  long counts[2] = {0, 0}, all[2] = {0, 0};  // rows given; rows outside or missing
  for (const Box& b : local) {
    if (b.empty()) continue;
    counts[0] += b.num_cells();
    const Box inside = intersect(b, p.extent);
    if (inside.empty() || inside.num_cells() != b.num_cells()) counts[1] += 1;
  }
  MPI_Allreduce(counts, all, 2, MPI_LONG, MPI_SUM, comm);
  long expected = p.extent.num_cells();
  if (p.exists) {
    expected = 0;
    for_each_cell(p.extent, [&](int i, int j, int k) { expected += p.exists(i, j, k) ? 1 : 0; });
  }
  UROSIM_CHECK(all[1] == 0 && all[0] == expected, "fluid linear solver: the ranks hold ", all[0],
               " rows, the system has ", expected,
               all[1] > 0 ? " (and some boxes leave the extent)" : "",
               "; each row must be on exactly one rank");
}

bool is_singular(const StencilProblem& p, const std::array<bool, 3>& periodic,
                 const std::vector<Box>& local, MPI_Comm comm) {
  int anchored = p.shift != 0;
  for (const Box& box : local)
    for_each_cell(box, [&](int i, int j, int k) {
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
