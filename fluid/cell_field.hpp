#pragma once
/// One scalar per cell of a rank's box, with `ghosts` layers around it for the stencils that reach
/// across the box's faces (AMReX's FArrayBox: plain storage, x fastest, indexed in global cells).
#include <cstddef>
#include <vector>

#include "fluid/box.hpp"

namespace urosim::fluid {

class Decomposition;

class CellField {
 public:
  CellField(const Box& box, int ghosts)
      : box_(box), grown_(box.grown(ghosts)), ghosts_(ghosts), data_(grown_.num_cells(), 0.0) {}

  const Box& box() const { return box_; }
  /// The box with its ghost layers.
  const Box& grown() const { return grown_; }
  int ghosts() const { return ghosts_; }
  /// The value of global cell (i, j, k), inside the grown box.
  double& operator()(int i, int j, int k) { return data_[index(i, j, k)]; }
  double operator()(int i, int j, int k) const { return data_[index(i, j, k)]; }
  std::vector<double>& data() { return data_; }
  const std::vector<double>& data() const { return data_; }

 private:
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k - grown_.lo[2]) * grown_.size(1) + (j - grown_.lo[1])) *
               grown_.size(0) +
           (i - grown_.lo[0]);
  }
  Box box_, grown_;
  int ghosts_;
  std::vector<double> data_;
};

/// Copies the cells of b (inside f's grown box) into buf, x fastest (hypre's box order too).
void pack(const CellField& f, const Box& b, std::vector<double>& buf);

/// Fills the ghost layers that lie inside the grid (or across a periodic face) from the ranks
/// that own those cells. Directions go x, y, z, each slab spanning the grown box in the other two,
/// so edges and corners arrive too. Ghosts beyond a non-periodic face are left to the boundary
/// conditions. Collective over the decomposition's communicator.
void exchange_ghosts(CellField& field, const Decomposition& decomposition);

}  // namespace urosim::fluid
