#include "fluid/decomposition.hpp"

#include "common/error.hpp"

namespace urosim::fluid {

Decomposition::Decomposition(MPI_Comm comm, std::array<int, 3> cells, std::array<bool, 3> periodic,
                             std::array<int, 3> dims, int min_cells)
    : cells_(cells), periodic_(periodic) {
  int nranks = 0;
  MPI_Comm_size(comm, &nranks);
  for (int d = 0; d < 3; ++d)
    UROSIM_CHECK(cells[d] >= 1, "fluid.grid.cells: ", cells[d], " cells in direction ", "xyz"[d],
                 "; each direction needs at least 1");
  int given = 1;
  for (int d = 0; d < 3; ++d) {
    UROSIM_CHECK(dims[d] >= 0, "fluid.ranks: process grid entry ", dims[d], " must be >= 0");
    if (dims[d] > 0) given *= dims[d];
  }
  UROSIM_CHECK(nranks % given == 0, "fluid.ranks: a process grid of ", dims[0], " x ", dims[1],
               " x ", dims[2], " does not divide the ", nranks, " ranks");
  MPI_Dims_create(nranks, 3, dims.data());
  dims_ = dims;
  for (int d = 0; d < 3; ++d)
    UROSIM_CHECK(cells[d] / dims[d] >= min_cells, "fluid.grid.cells: ", cells[d],
                 " cells in direction ", "xyz"[d], " cannot be split over ", dims[d],
                 " ranks (each needs at least ", min_cells, "); use fewer ranks or more cells");

  const std::array<int, 3> wrap{periodic[0], periodic[1], periodic[2]};
  // Ranks keep their order (reorder 0): box r is rank r's in the input communicator too.
  MPI_Cart_create(comm, 3, dims.data(), wrap.data(), 0, &cart_);
  MPI_Comm_rank(cart_, &rank_);
  boxes_.resize(nranks);
  for (int r = 0; r < nranks; ++r) {
    std::array<int, 3> c{};
    MPI_Cart_coords(cart_, r, 3, c.data());
    for (int d = 0; d < 3; ++d) {
      boxes_[r].lo[d] = split_start(cells[d], dims[d], c[d]);
      boxes_[r].hi[d] = split_start(cells[d], dims[d], c[d] + 1);
    }
  }
  for (int d = 0; d < 3; ++d)
    MPI_Cart_shift(cart_, d, 1, &neighbours_[2 * d], &neighbours_[2 * d + 1]);
}

Decomposition::~Decomposition() {
  if (cart_ != MPI_COMM_NULL) MPI_Comm_free(&cart_);
}

}  // namespace urosim::fluid
