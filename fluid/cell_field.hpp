#pragma once
/// One scalar per cell of a rank's box, with `ghosts` layers around it for the stencils that reach
/// across the box's faces (AMReX's FArrayBox: plain storage, x fastest, indexed in global cells).
#include <cstddef>
#include <span>
#include <vector>

#include "fluid/box.hpp"

namespace urosim::fluid {

/// A view: the storage belongs to the PatchField that made it.
class CellField {
 public:
  /// storage: box.grown(ghosts).num_cells() values, kept by the caller.
  CellField(const Box& box, int ghosts, double* storage)
      : box_(box),
        grown_(box.grown(ghosts)),
        ghosts_(ghosts),
        data_(storage, static_cast<std::size_t>(grown_.num_cells())) {}

  const Box& box() const { return box_; }
  /// The box with its ghost layers.
  const Box& grown() const { return grown_; }
  int ghosts() const { return ghosts_; }
  /// The value of global cell (i, j, k), inside the grown box.
  double& operator()(int i, int j, int k) { return data_[index(i, j, k)]; }
  double operator()(int i, int j, int k) const { return data_[index(i, j, k)]; }
  std::span<double> data() { return data_; }
  std::span<const double> data() const { return data_; }

 private:
  friend class PatchField;
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k - grown_.lo[2]) * grown_.size(1) + (j - grown_.lo[1])) *
               grown_.size(0) +
           (i - grown_.lo[0]);
  }
  Box box_, grown_;
  int ghosts_;
  std::span<double> data_;
};

/// Copies the cells of b (inside f's grown box) into buf, x fastest (hypre's box order too).
void pack(const CellField& f, const Box& b, std::vector<double>& buf);
/// Appends the cells of b to buf, x fastest.
void pack_append(const CellField& f, const Box& b, std::vector<double>& buf);
/// Writes the cells of b from buf starting at `at`; returns the position after them.
std::size_t unpack(CellField& f, const Box& b, const std::vector<double>& buf, std::size_t at);

/// One CellField per patch of this rank (AMReX's MultiFab): a field on the whole domain. The
/// patches lie one after another in one array (each with its ghosts, x fastest), hypre's
/// layout of a vector on the same boxes: its solvers can work in the field itself.
class PatchField {
 public:
  PatchField() = default;
  PatchField(const std::vector<Box>& boxes, int ghosts) {
    std::size_t total = 0;
    for (const Box& b : boxes)
      total += static_cast<std::size_t>(b.grown(ghosts).num_cells());
    storage_.assign(total, 0.0);
    patches_.reserve(boxes.size());
    std::size_t at = 0;
    for (const Box& b : boxes) {
      patches_.emplace_back(b, ghosts, storage_.data() + at);
      at += patches_.back().data().size();
    }
  }
  PatchField(const PatchField& o) : storage_(o.storage_), patches_(o.patches_) { rebind(); }
  PatchField& operator=(const PatchField& o) {
    if (this != &o) {
      storage_ = o.storage_;
      patches_ = o.patches_;
      rebind();
    }
    return *this;
  }
  // A moved vector keeps its buffer, so the views stay right.
  PatchField(PatchField&&) noexcept = default;
  PatchField& operator=(PatchField&&) noexcept = default;

  std::size_t size() const { return patches_.size(); }
  CellField& operator[](std::size_t p) { return patches_[p]; }
  const CellField& operator[](std::size_t p) const { return patches_[p]; }
  auto begin() { return patches_.begin(); }
  auto end() { return patches_.end(); }
  auto begin() const { return patches_.begin(); }
  auto end() const { return patches_.end(); }
  int ghosts() const { return patches_.empty() ? 0 : patches_.front().ghosts(); }
  /// Every patch's values, ghosts included, patch after patch.
  std::span<double> storage() { return storage_; }
  std::span<const double> storage() const { return storage_; }

 private:
  void rebind() {
    std::size_t at = 0;
    for (CellField& c : patches_) {
      c.data_ = std::span<double>(storage_.data() + at, c.data_.size());
      at += c.data_.size();
    }
  }
  std::vector<double> storage_;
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
