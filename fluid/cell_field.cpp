#include "fluid/cell_field.hpp"

#include "fluid/decomposition.hpp"

namespace urosim::fluid {

namespace {

// The slab of `width` cells at side `side` of direction d: inside the box (send) or in its
// ghosts (receive), spanning the grown box in the other directions.
Box slab(const CellField& f, int d, int side, bool ghost) {
  Box b = f.grown();
  const int g = f.ghosts();
  if (side == 0) {
    b.lo[d] = ghost ? f.box().lo[d] - g : f.box().lo[d];
    b.hi[d] = b.lo[d] + g;
  } else {
    b.hi[d] = ghost ? f.box().hi[d] + g : f.box().hi[d];
    b.lo[d] = b.hi[d] - g;
  }
  return b;
}

void unpack(CellField& f, const Box& b, const std::vector<double>& buf) {
  std::size_t n = 0;
  for_each_cell(b, [&](int i, int j, int k) { f(i, j, k) = buf[n++]; });
}

}  // namespace

void pack(const CellField& f, const Box& b, std::vector<double>& buf) {
  buf.clear();
  for_each_cell(b, [&](int i, int j, int k) { buf.push_back(f(i, j, k)); });
}

void exchange_ghosts(CellField& field, const Decomposition& dec) {
  if (field.ghosts() == 0) return;
  std::vector<double> send, recv;
  for (int d = 0; d < 3; ++d)
    for (int side = 0; side < 2; ++side) {
      // Send my slab at `side` to that neighbour; receive the opposite neighbour's into my
      // ghosts on the other side.
      const int to = dec.neighbour(d, side), from = dec.neighbour(d, 1 - side);
      const Box out = slab(field, d, side, false), in = slab(field, d, 1 - side, true);
      pack(field, out, send);
      recv.resize(static_cast<std::size_t>(in.num_cells()));
      MPI_Sendrecv(send.data(), static_cast<int>(send.size()), MPI_DOUBLE, to, 2 * d + side,
                   recv.data(), static_cast<int>(recv.size()), MPI_DOUBLE, from, 2 * d + side,
                   dec.comm(), MPI_STATUS_IGNORE);
      if (from != MPI_PROC_NULL) unpack(field, in, recv);
    }
}

}  // namespace urosim::fluid
