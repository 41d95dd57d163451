#include "fluid/decomposition.hpp"

#include <algorithm>

#include "common/error.hpp"

namespace urosim::fluid {

namespace {

int wrap(int i, int n) {
  return ((i % n) + n) % n;
}

}  // namespace

// MPI_Dims_create balances the counts and ignores the cells, the wrong aim on a long box: Domain
// 4's 64 x 448 x 680 cells on 2 ranks are cut across x, 448 x 680 cells on the cut, instead of
// across z, 64 x 448. Ties go to the later direction: z-planes are contiguous (x runs fastest), and
// a patch keeps its long x-lines (the 64^3 cavity on 2 ranks: 0.0494 s a step cut across x, 0.0459
// across z).
std::array<int, 3> process_grid(int nranks, const std::array<int, 3>& cells,
                                const std::array<bool, 3>& periodic,
                                const std::array<int, 3>& given, int min_cells) {
  std::array<int, 3> best{};
  double best_halo = 0;
  for (int a = 1; a <= nranks; ++a)
    for (int b = 1; a * b <= nranks; ++b) {
      if (nranks % (a * b) != 0) continue;
      const std::array<int, 3> d{a, b, nranks / (a * b)};
      bool fits = true;
      for (int e = 0; e < 3; ++e)
        fits = fits && (given[e] == 0 || given[e] == d[e]) && cells[e] / d[e] >= min_cells;
      if (!fits) continue;
      double halo = 0;  // the cut planes' cells
      for (int e = 0; e < 3; ++e) {
        const int cuts = periodic[e] && d[e] > 1 ? d[e] : d[e] - 1;
        halo += static_cast<double>(cuts) * cells[(e + 1) % 3] * cells[(e + 2) % 3];
      }
      // The first of equal halos has the most ranks along z (the order of the loops).
      if (best[0] == 0 || halo < best_halo) {
        best = d;
        best_halo = halo;
      }
    }
  return best;
}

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
  const std::array<int, 3> least = process_grid(nranks, cells, periodic, dims, min_cells);
  if (least[0] > 0)
    dims = least;
  else
    MPI_Dims_create(nranks, 3, dims.data());  // none fits: the check below names the direction
  dims_ = dims;
  for (int d = 0; d < 3; ++d)
    UROSIM_CHECK(cells[d] / dims[d] >= min_cells, "fluid.grid.cells: ", cells[d],
                 " cells in direction ", "xyz"[d], " cannot be split over ", dims[d],
                 " ranks (each needs at least ", min_cells, "); use fewer ranks or more cells");

  const std::array<int, 3> wrap_flags{periodic[0], periodic[1], periodic[2]};
  // Ranks keep their order (reorder 0): patch r is rank r's in the input communicator too.
  MPI_Cart_create(comm, 3, dims.data(), wrap_flags.data(), 0, &comm_);
  all_.resize(nranks);
  owner_.resize(nranks);
  for (int r = 0; r < nranks; ++r) {
    std::array<int, 3> c{};
    MPI_Cart_coords(comm_, r, 3, c.data());
    for (int d = 0; d < 3; ++d) {
      all_[r].lo[d] = split_start(cells[d], dims[d], c[d]);
      all_[r].hi[d] = split_start(cells[d], dims[d], c[d] + 1);
    }
    owner_[r] = r;
  }
  finish();
}

Decomposition::Decomposition(MPI_Comm comm, std::array<int, 3> cells, std::array<bool, 3> periodic,
                             std::array<int, 3> block,
                             const std::vector<std::array<int, 3>>& active, int min_cells)
    : cells_(cells), block_(block), periodic_(periodic) {
  int nranks = 0;
  MPI_Comm_size(comm, &nranks);
  for (int d = 0; d < 3; ++d) {
    UROSIM_CHECK(block[d] >= min_cells, "fluid.grid.blocks.size: ", block[d], " cells in ",
                 "xyz"[d], "; a block needs at least ", min_cells);
    blocks_[d] = (cells[d] + block[d] - 1) / block[d];
    // The last block takes the remainder; it must not be too thin for the stencils either.
    const int last = cells[d] - (blocks_[d] - 1) * block[d];
    UROSIM_CHECK(last >= min_cells, "fluid.grid.blocks.size: ", block[d], " cells in ", "xyz"[d],
                 " leave a last block of ", last, " of the ", cells[d],
                 " cells; choose a size that divides them more evenly");
  }
  mask_.assign(static_cast<std::size_t>(blocks_[0]) * blocks_[1] * blocks_[2], 0);
  for (const auto& b : active) {
    for (int d = 0; d < 3; ++d)
      UROSIM_CHECK(b[d] >= 0 && b[d] < blocks_[d], "fluid.grid.blocks: block (", b[0], ", ", b[1],
                   ", ", b[2], ") lies outside the grid's ", blocks_[0], " x ", blocks_[1], " x ",
                   blocks_[2], " blocks");
    mask_[(static_cast<std::size_t>(b[2]) * blocks_[1] + b[1]) * blocks_[0] + b[0]] = 1;
  }
  std::vector<Box> boxes;
  long total = 0;
  for (int k = 0; k < blocks_[2]; ++k)
    for (int j = 0; j < blocks_[1]; ++j)
      for (int i = 0; i < blocks_[0]; ++i)
        if (mask_[(static_cast<std::size_t>(k) * blocks_[1] + j) * blocks_[0] + i]) {
          Box b;
          const std::array<int, 3> idx{i, j, k};
          for (int d = 0; d < 3; ++d) {
            b.lo[d] = idx[d] * block[d];
            b.hi[d] = std::min(cells[d], b.lo[d] + block[d]);
          }
          total += b.num_cells();
          boxes.push_back(b);
        }
  UROSIM_CHECK(!boxes.empty(), "fluid.grid.blocks: no active block; the domain would be empty");
  UROSIM_CHECK(static_cast<int>(boxes.size()) >= nranks, "fluid.grid.blocks: ", boxes.size(),
               " active blocks cannot be shared by ", nranks,
               " ranks; use fewer ranks or smaller blocks");
  // Contiguous runs of nearly equal cell counts: a block goes to the rank its first cell's
  // share of the total points at, never skipping a rank and leaving each rank one block.
  all_ = boxes;
  owner_.assign(boxes.size(), 0);
  const int n = static_cast<int>(boxes.size());
  long before = 0;
  int prev = -1;
  for (int b = 0; b < n; ++b) {
    int r = static_cast<int>(before * nranks / total);
    r = std::min(std::max(r, prev), prev + 1);
    r = std::min(std::max(r, nranks - (n - b)), nranks - 1);
    owner_[b] = prev = r;
    before += boxes[b].num_cells();
  }
  MPI_Comm_dup(comm, &comm_);
  finish();
}

void Decomposition::finish() {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
  active_cells_ = 0;
  for (std::size_t p = 0; p < all_.size(); ++p) {
    active_cells_ += all_[p].num_cells();
    if (owner_[p] == rank_) local_.push_back(all_[p]);
  }
}

Decomposition::~Decomposition() {
  if (comm_ != MPI_COMM_NULL) MPI_Comm_free(&comm_);
}

bool Decomposition::active(int i, int j, int k) const {
  std::array<int, 3> idx{i, j, k};
  for (int d = 0; d < 3; ++d) {
    if (periodic_[d])
      idx[d] = wrap(idx[d], cells_[d]);
    else if (idx[d] < 0 || idx[d] >= cells_[d])
      return false;
  }
  if (mask_.empty()) return true;
  return mask_[(static_cast<std::size_t>(idx[2] / block_[2]) * blocks_[1] + idx[1] / block_[1]) *
                   blocks_[0] +
               idx[0] / block_[0]] != 0;
}

bool Decomposition::face_exists(int d, int i, int j, int k) const {
  std::array<int, 3> below{i, j, k};
  below[d] -= 1;
  return active(i, j, k) || active(below[0], below[1], below[2]);
}

}  // namespace urosim::fluid
