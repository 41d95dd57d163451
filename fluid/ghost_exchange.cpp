#include "fluid/ghost_exchange.hpp"

namespace urosim::fluid {

GhostExchange::GhostExchange(const Decomposition& dec, Centring centring, int ghosts)
    : dec_(dec), ghosts_(ghosts) {
  if (ghosts == 0) return;
  const std::vector<Box> owned = centred_boxes(dec, centring, /*all=*/true);
  std::vector<int> local_index(owned.size(), -1);
  for (int p = 0, n = 0; p < static_cast<int>(owned.size()); ++p)
    if (dec.owner(p) == dec.rank()) local_index[p] = n++;
  // The periodic images to look at: 0 or +-N in each periodic direction.
  std::vector<std::array<int, 3>> shifts;
  for (int a = -1; a <= 1; ++a)
    for (int b = -1; b <= 1; ++b)
      for (int c = -1; c <= 1; ++c) {
        const std::array<int, 3> m{a, b, c};
        std::array<int, 3> s{};
        bool ok = true;
        for (int d = 0; d < 3; ++d) {
          if (m[d] != 0 && !dec.periodic()[d]) ok = false;
          s[d] = m[d] * dec.cells()[d];
        }
        if (ok) shifts.push_back(s);
      }
  // (receiver, sender, image) in one global order that every rank walks alike.
  for (std::size_t r = 0; r < owned.size(); ++r) {
    const Box grown = owned[r].grown(ghosts);
    const int to_rank = dec.owner(r);
    for (std::size_t q = 0; q < owned.size(); ++q) {
      const int from_rank = dec.owner(q);
      if (to_rank != dec.rank() && from_rank != dec.rank()) continue;
      for (const auto& s : shifts) {
        if (q == r && s == std::array<int, 3>{0, 0, 0}) continue;
        const Box meet = intersect(grown, shifted(owned[q], s));
        if (meet.empty()) continue;
        const Box source = shifted(meet, {-s[0], -s[1], -s[2]});
        if (to_rank == dec.rank() && from_rank == dec.rank())
          copies_.push_back({local_index[q], local_index[r], meet, s});
        else if (to_rank == dec.rank())
          receives_[from_rank].push_back({local_index[r], meet});
        else
          sends_[to_rank].push_back({local_index[q], source});
      }
    }
  }
}

// The messages of one exchange: `out` pieces packed and sent to each peer, `in` pieces received
// from each and stored (or added), while `local` does this rank's own copies. Both ends walk the
// pieces in the plan's one global order, so the messages need no headers.
template <typename Local>
void GhostExchange::exchange(PatchField& field, const std::map<int, std::vector<Piece>>& out_pieces,
                             const std::map<int, std::vector<Piece>>& in_pieces, int tag, bool add,
                             Local&& local) const {
  std::vector<MPI_Request> requests;
  std::map<int, std::vector<double>> in, out;
  for (const auto& [peer, pieces] : in_pieces) {
    std::size_t n = 0;
    for (const Piece& p : pieces)
      n += static_cast<std::size_t>(p.box.num_cells());
    in[peer].resize(n);
    requests.emplace_back();
    MPI_Irecv(in[peer].data(), static_cast<int>(n), MPI_DOUBLE, peer, tag, dec_.comm(),
              &requests.back());
  }
  for (const auto& [peer, pieces] : out_pieces) {
    std::vector<double>& buf = out[peer];
    for (const Piece& p : pieces)
      pack_append(field[p.patch], p.box, buf);
    requests.emplace_back();
    MPI_Isend(buf.data(), static_cast<int>(buf.size()), MPI_DOUBLE, peer, tag, dec_.comm(),
              &requests.back());
  }
  local();
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
  for (const auto& [peer, pieces] : in_pieces) {
    std::size_t at = 0;
    const std::vector<double>& buf = in.at(peer);
    for (const Piece& p : pieces) {
      if (add)
        for_each_cell(p.box, [&](int i, int j, int k) { field[p.patch](i, j, k) += buf[at++]; });
      else
        at = unpack(field[p.patch], p.box, buf, at);
    }
  }
}

void GhostExchange::fill(PatchField& field) const {
  if (ghosts_ == 0) return;
  exchange(field, sends_, receives_, 0, false, [&] {
    for (const Copy& c : copies_) {
      const CellField& from = field[c.from];
      CellField& to = field[c.to];
      for_each_cell(c.to_box, [&](int i, int j, int k) {
        to(i, j, k) = from(i - c.shift[0], j - c.shift[1], k - c.shift[2]);
      });
    }
  });
}

void GhostExchange::accumulate(PatchField& field) const {
  if (ghosts_ == 0) return;
  // fill() backwards: each ghost piece goes to the patch that owns its cells and is added there.
  exchange(field, receives_, sends_, 1, true, [&] {
    for (const Copy& c : copies_) {
      const CellField& ghost = field[c.to];
      CellField& owner = field[c.from];
      for_each_cell(c.to_box, [&](int i, int j, int k) {
        owner(i - c.shift[0], j - c.shift[1], k - c.shift[2]) += ghost(i, j, k);
      });
    }
  });
  // The ghosts' share now lives with the owners.
  for (CellField& c : field)
    for (int d = 0; d < 3; ++d)
      for (int side = 0; side < 2; ++side) {
        Box layer = c.grown();
        if (side == 0)
          layer.hi[d] = c.box().lo[d];
        else
          layer.lo[d] = c.box().hi[d];
        for_each_cell(layer, [&](int i, int j, int k) { c(i, j, k) = 0; });
      }
}

}  // namespace urosim::fluid
