#pragma once
/// One scalar per cell of a rank's box, with `ghosts` layers around it for the stencils that reach
/// across the box's faces (AMReX's FArrayBox: plain storage, x fastest, indexed in global cells).
#include <cstddef>
#include <vector>

#include "fluid/box.hpp"

namespace urosim::fluid {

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
/// Appends the cells of b to buf, x fastest.
void pack_append(const CellField& f, const Box& b, std::vector<double>& buf);
/// Writes the cells of b from buf starting at `at`; returns the position after them.
std::size_t unpack(CellField& f, const Box& b, const std::vector<double>& buf, std::size_t at);

/// One CellField per patch of this rank (AMReX's MultiFab): a field on the whole domain.
class PatchField {
 public:
  PatchField() = default;
  PatchField(const std::vector<Box>& boxes, int ghosts) {
    patches_.reserve(boxes.size());
    for (const Box& b : boxes)
      patches_.emplace_back(b, ghosts);
  }
  std::size_t size() const { return patches_.size(); }
  CellField& operator[](std::size_t p) { return patches_[p]; }
  const CellField& operator[](std::size_t p) const { return patches_[p]; }
  auto begin() { return patches_.begin(); }
  auto end() { return patches_.end(); }
  auto begin() const { return patches_.begin(); }
  auto end() const { return patches_.end(); }
  int ghosts() const { return patches_.empty() ? 0 : patches_.front().ghosts(); }

 private:
  std::vector<CellField> patches_;
};

/// Calls f(i, j, k, value) for every cell of every patch of the field.
template <typename F>
void for_each_value(const PatchField& field, F&& f) {
  for (const CellField& c : field)
    for_each_cell(c.box(), [&](int i, int j, int k) { f(i, j, k, c(i, j, k)); });
}

/// Sets every cell of every patch to f(i, j, k).
template <typename F>
void assign(PatchField& field, F&& f) {
  for (CellField& c : field)
    for_each_cell(c.box(), [&](int i, int j, int k) { c(i, j, k) = f(i, j, k); });
}

}  // namespace urosim::fluid
