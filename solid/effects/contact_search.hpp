#pragma once
/// Candidate search of the lumen contact: a uniform binning of the surface faces by their
/// bounding boxes (in the spirit of Munjiza's NBS, thesis 2.3: every face sits in the cells its box
/// touches, so a node looks at its own cell only; O(n) with counting sorts, no comparisons), and
/// Verlet-style reuse of the per-node candidate lists.
///
/// A face must be a candidate of every node that may pair with it before the next build: one
/// within `reach` of its plane whose foot point lies within `edge_slack` x its longest edge of the
/// triangle, and whose normal makes n_node . n_face < facing. The lists are rebuilt when some node
/// has moved more than half the skin, or some face or node normal has turned by more than `turn`
/// (|n - n_build| > turn), since the last build. Within those bounds a face's box need only grow by
/// reach x (|n_c| + turn) along axis c, not by reach in every direction: the slab in front of and
/// behind a face is thin across it. A face whose normal faced the node's by more than the turns
/// allow (same side of the lumen) is left out at the build.
#include <array>
#include <span>
#include <vector>

namespace urosim::solid {

class ContactSearch {
 public:
  struct Options {
    double reach = 0;       ///< cm: the largest |d| of a pair
    double edge_slack = 0;  ///< the foot point's slack outside the triangle, per longest edge
    double skin = 0;        ///< cm, > 0: the margin that lets lists be reused
    double turn = 0.1;      ///< the largest |n - n_build| before a rebuild
    double facing = 1;      ///< pairs need n_node . n_face < facing
  };

  /// `faces`: triangles in local node indices 0..num_nodes-1. `exclude_start`/`exclude` (CSR, per
  /// node): the nodes whose faces a node never pairs with (itself and its surface neighbours).
  ContactSearch(std::vector<std::array<int, 3>> faces, int num_nodes,
                std::vector<int> exclude_start, std::vector<int> exclude, const Options& options);

  /// Brings the lists up to date for positions x, unit face normals and unit node normals (3 per
  /// local node or face). Returns true when it rebuilt them. No allocation once the lists'
  /// capacities have settled.
  bool update(std::span<const double> x, std::span<const double> face_normal,
              std::span<const double> node_normal);

  /// The candidate faces of node i (indices into `faces`, increasing).
  std::span<const int> candidates(int i) const {
    return {cand_.data() + cand_start_[i], cand_.data() + cand_start_[i + 1]};
  }
  /// Every face that is some node's candidate (increasing): the only faces a step must prepare.
  std::span<const int> active_faces() const { return active_; }
  long rebuilds() const { return rebuilds_; }
  std::size_t num_candidates() const { return cand_.size(); }
  const Options& options() const { return o_; }

 private:
  void rebuild(std::span<const double> x, std::span<const double> face_normal,
               std::span<const double> node_normal);
  bool excluded(int i, const std::array<int, 3>& f) const;

  std::vector<std::array<int, 3>> faces_;
  int n_;
  std::vector<int> ex_start_, ex_;
  Options o_;
  long rebuilds_ = 0;
  std::vector<double> x_build_, fn_build_, nn_build_;  // at the last build
  std::vector<double> box_;                            // 6 per face: grown lo, hi
  std::vector<int> cell_start_, cell_faces_;           // CSR: cell -> faces
  std::vector<int> cursor_;                            // fill positions of the counting sort
  std::vector<int> face_cells_;                        // 6 per face: cell index ranges
  std::vector<int> cand_start_, cand_;                 // CSR: node -> candidate faces
  std::vector<int> active_;                            // faces in any list
  std::vector<unsigned char> is_active_;
};

}  // namespace urosim::solid
