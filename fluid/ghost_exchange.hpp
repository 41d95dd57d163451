#pragma once
/// Fills the ghost layers of a field's patches from the patches (on any rank, or across a
/// periodic face) that own those cells (AMReX's FillBoundary). The plan (which box of which
/// patch goes where) is made once per centring and ghost width; every rank derives both its
/// sends and its receives from the global patch list, in the same order, so the messages need
/// no headers. Ghosts that no patch owns (beyond the grid's faces, or in a removed block) are
/// left to the boundary conditions.
#include <array>
#include <map>
#include <vector>

#include "fluid/cell_field.hpp"
#include "fluid/decomposition.hpp"
#include "fluid/grid.hpp"

namespace urosim::fluid {

class GhostExchange {
 public:
  GhostExchange(const Decomposition& dec, Centring centring, int ghosts);
  /// Collective over the decomposition's communicator.
  void fill(PatchField& field) const;
  /// The reverse (AMReX's SumBoundary): every ghost value is added to the cell that owns it,
  /// and the ghosts are zeroed; what the immersed boundary spreads past a patch lands where it
  /// belongs. Ghosts no patch owns are zeroed too. Collective.
  void accumulate(PatchField& field) const;

 private:
  struct Piece {
    int patch;  ///< the local patch (receiver's, or sender's)
    Box box;    ///< in that patch's indices
  };
  struct Copy {
    int from, to;              ///< local patches
    Box to_box;                ///< in the receiver's indices
    std::array<int, 3> shift;  ///< receiver index = sender index + shift
  };
  template <typename Local>
  void exchange(PatchField& field, const std::map<int, std::vector<Piece>>& out_pieces,
                const std::map<int, std::vector<Piece>>& in_pieces, int tag, bool add,
                Local&& local) const;
  const Decomposition& dec_;
  int ghosts_;
  std::map<int, std::vector<Piece>> sends_, receives_;  // by peer rank
  std::vector<Copy> copies_;                            // both ends on this rank
};

}  // namespace urosim::fluid
