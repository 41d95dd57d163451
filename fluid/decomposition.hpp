#pragma once
/// The fluid grid's cells split over the ranks of a communicator as a 3D Cartesian process grid
/// (thesis 4.3 ran 24-32 processes; issue 4: given dims or MPI_Dims_create, uneven splits). Rank
/// r's box holds n / p cells of a direction, one more for the first n % p ranks along it.
#include <mpi.h>

#include <array>
#include <vector>

#include "fluid/box.hpp"

namespace urosim::fluid {

class Decomposition {
 public:
  /// `cells`: the global grid; `periodic` per direction; `dims`: the process grid, 0 entries
  /// free (MPI_Dims_create fills them); every rank's box needs `min_cells` per direction.
  /// @throws InputError naming fluid.grid.cells / fluid.ranks when the grid is too small for the
  /// ranks or dims do not multiply to the communicator's size.
  Decomposition(MPI_Comm comm, std::array<int, 3> cells, std::array<bool, 3> periodic,
                std::array<int, 3> dims = {0, 0, 0}, int min_cells = 2);
  ~Decomposition();
  Decomposition(const Decomposition&) = delete;
  Decomposition& operator=(const Decomposition&) = delete;

  MPI_Comm comm() const { return cart_; }
  int rank() const { return rank_; }
  int size() const { return static_cast<int>(boxes_.size()); }
  const std::array<int, 3>& cells() const { return cells_; }
  const std::array<int, 3>& dims() const { return dims_; }
  const std::array<bool, 3>& periodic() const { return periodic_; }
  /// This rank's cells, in global indices.
  const Box& local() const { return boxes_[rank_]; }
  const Box& box_of(int rank) const { return boxes_[rank]; }
  /// The rank across face `side` (0 lower, 1 upper) of direction d; MPI_PROC_NULL at a
  /// non-periodic boundary of the grid.
  int neighbour(int d, int side) const { return neighbours_[2 * d + side]; }
  /// Whether this rank's box touches the grid's lower / upper face in direction d.
  bool at_lower(int d) const { return local().lo[d] == 0; }
  bool at_upper(int d) const { return local().hi[d] == cells_[d]; }

 private:
  MPI_Comm cart_ = MPI_COMM_NULL;
  int rank_ = 0;
  std::array<int, 3> cells_, dims_;
  std::array<bool, 3> periodic_;
  std::vector<Box> boxes_;
  std::array<int, 6> neighbours_{};
};

/// The start of part r of n cells split into p parts (the first n % p parts one cell larger).
inline int split_start(int n, int p, int r) {
  return r * (n / p) + (r < n % p ? r : n % p);
}

}  // namespace urosim::fluid
