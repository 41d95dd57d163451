#pragma once
/// The fluid grid's cells as patches (boxes) owned by the ranks of a communicator (AMReX's
/// BoxArray + DistributionMapping).
///
/// Whole box: a 3D Cartesian process grid (given dims or MPI_Dims_create), one patch per rank,
/// uneven splits allowed (n / p cells of a direction, one more for the first n % p ranks; the
/// thesis ran 24-32 processes).
///
/// Reduced domain (thesis 4.3, "removing the unused blocks"): the box cut into blocks of a given
/// size, only the active ones kept; cells of removed blocks are neither stored nor solved. The
/// active blocks, in lexicographic order (x fastest), go to the ranks in contiguous runs of
/// nearly equal cell counts, one patch per block.
#include <mpi.h>

#include <array>
#include <vector>

#include "common/error.hpp"
#include "fluid/box.hpp"

namespace urosim::fluid {

/// The process grid of `nranks` whose cuts cross the fewest cells (the halo the ranks exchange)
/// among those that keep the nonzero entries of `given` and leave every rank `min_cells` a
/// direction; ties go to more ranks along z. All zero when none fits.
std::array<int, 3> process_grid(int nranks, const std::array<int, 3>& cells,
                                const std::array<bool, 3>& periodic,
                                const std::array<int, 3>& given, int min_cells);

class Decomposition {
 public:
  /// The whole box. `dims`: the process grid, 0 entries free; every rank's patch needs
  /// `min_cells` per direction.
  /// @throws InputError naming fluid.grid.cells / fluid.ranks when the grid is too small for the
  /// ranks or dims do not multiply to the communicator's size.
  Decomposition(MPI_Comm comm, std::array<int, 3> cells, std::array<bool, 3> periodic,
                std::array<int, 3> dims = {0, 0, 0}, int min_cells = 2);
  /// The active blocks of size `block` (the last block of a direction may be smaller), each
  /// given by its block index.
  /// @throws InputError naming fluid.grid.blocks for a block index outside the grid, no active
  /// block, fewer blocks than ranks or a block thinner than `min_cells`.
  Decomposition(MPI_Comm comm, std::array<int, 3> cells, std::array<bool, 3> periodic,
                std::array<int, 3> block, const std::vector<std::array<int, 3>>& active,
                int min_cells = 2);
  ~Decomposition();
  Decomposition(const Decomposition&) = delete;
  Decomposition& operator=(const Decomposition&) = delete;

  MPI_Comm comm() const { return comm_; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  const std::array<int, 3>& cells() const { return cells_; }
  const std::array<bool, 3>& periodic() const { return periodic_; }
  /// The process grid of a whole-box decomposition; {0, 0, 0} for blocks.
  const std::array<int, 3>& dims() const { return dims_; }
  bool reduced() const { return !mask_.empty(); }

  /// This rank's patches, and every rank's (with their owners), in global cell indices.
  const std::vector<Box>& patches() const { return local_; }
  const std::vector<Box>& all_patches() const { return all_; }
  int owner(std::size_t patch) const { return owner_[patch]; }
  /// The one patch of this rank in a whole-box decomposition (there each rank has exactly one).
  const Box& local() const {
    UROSIM_ASSERT(local_.size() == 1);
    return local_.front();
  }
  /// The cells in the domain: the whole box, or the active blocks.
  long active_cells() const { return active_cells_; }

  /// Whether cell (i, j, k), wrapped across periodic faces, belongs to the domain.
  bool active(int i, int j, int k) const;
  /// Whether the face of direction d at (i, j, k) (the lower face of cell (i, j, k)) lies on a
  /// cell of the domain: the lower face of an active cell, or the upper face of one.
  bool face_exists(int d, int i, int j, int k) const;

 private:
  void finish();
  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1;
  std::array<int, 3> cells_, dims_{0, 0, 0}, block_{0, 0, 0}, blocks_{0, 0, 0};
  std::array<bool, 3> periodic_;
  std::vector<Box> all_, local_;
  std::vector<int> owner_;
  std::vector<char> mask_;  // active block flags, x fastest (empty: the whole box)
  long active_cells_ = 0;
};

/// The start of part r of n cells split into p parts (the first n % p parts one cell larger).
inline int split_start(int n, int p, int r) {
  return r * (n / p) + (r < n % p ? r : n % p);
}

}  // namespace urosim::fluid
