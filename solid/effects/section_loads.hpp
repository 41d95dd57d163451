#pragma once
/// Shared pieces of the section-based effects (contraction, intra_abdominal_pressure): the mesh's
/// cross-section rings flattened for the step loop, their centres, tributary areas, and the search
/// for the rings inside an arc-length interval.
#include <array>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "solid/mesh.hpp"
#include "solid/tet_kernels.hpp"

namespace urosim::solid {

/// The mesh's rings as flat arrays (CSR), copied once at construction so the per-step loops touch
/// contiguous memory and the effect does not depend on the mesh's lifetime.
struct SectionRings {
  std::vector<double> arc;    ///< arc length of ring k (cm), non-decreasing
  std::vector<Vec3> tangent;  ///< unit tangent of ring k (reference)
  std::vector<Vec3> centre0;  ///< reference centre: mean of the reference positions of its nodes
  std::vector<int> start;     ///< ring k's nodes are nodes[start[k] .. start[k + 1])
  std::vector<int> nodes;     ///< every node of each section (MeshRing::nodes)

  int size() const { return static_cast<int>(arc.size()); }
  std::span<const int> nodes_of(int k) const {
    return {nodes.data() + start[k], static_cast<std::size_t>(start[k + 1] - start[k])};
  }
  /// Mean spacing of successive rings (cm); 0 for a single ring.
  double mean_spacing() const;
  /// The rings with arc length in [lo, hi] (closed) as the index range [first, last), found by
  /// binary search. Empty when lo > hi.
  std::pair<int, int> between(double lo, double hi) const;
};

/// Flattens mesh.rings. `key` is the effect's path and `what` its name in the message.
/// @throws InputError when the mesh has no rings ("<key>: the mesh has no cross-section rings;
/// <what> needs a generated ureter or tube mesh"), a ring has no nodes, a tangent is zero, or the
/// rings are not in order of arc length.
SectionRings section_rings(const TetMesh& mesh, const std::string& key, const std::string& what);

/// Mean of the positions x (3 per node) of `nodes`.
inline Vec3 section_centre(std::span<const double> x, std::span<const int> nodes) {
  Vec3 c = Vec3::Zero();
  for (int n : nodes)
    c += Vec3(x[3 * n], x[3 * n + 1], x[3 * n + 2]);
  return c / static_cast<double>(nodes.size());
}

/// Tributary area of each node (cm^2, size num_nodes, zero off the faces): one third of each
/// triangle's reference area to each of its nodes (Eq 2.46).
std::vector<double> tributary_areas(const TetMesh& mesh, std::span<const std::array<int, 3>> faces);

}  // namespace urosim::solid
