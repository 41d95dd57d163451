#pragma once
/// The boundary surface of a tetrahedral mesh, found in O(n) by hashing faces, and its split into
/// named groups (lumen, outer, ends). Thesis 4.3.1 searched element pairs in O(n^2); a face of a
/// conforming tetrahedral mesh is shared by exactly two elements inside and belongs to one on the
/// boundary, so counting each sorted node triple once is enough.
///
/// This is the solid-independent version, on plain arrays, for the immersed-boundary surfaces that
/// both the solid and the fluid build (the solid's mesh has its own face sets).
#include <array>
#include <functional>
#include <span>
#include <vector>

namespace urosim::geometry {

/// The boundary faces of a tetrahedral mesh.
struct BoundaryFaces {
  /// Node triples ordered so that (b - a) x (c - a) points out of the mesh (away from the fourth
  /// node of the face's tetrahedron).
  std::vector<std::array<int, 3>> faces;
  /// The tetrahedron (index into the input) each face belongs to.
  std::vector<int> tet;
};

/// Faces that belong to exactly one tetrahedron, in the order (tetrahedron, local face) of the
/// input, so the result does not depend on the hash table's iteration order.
/// @param tets       node indices, 4 per tetrahedron (either orientation)
/// @param positions  node positions, 3 per node (cm)
/// @throws InputError for a node index outside [0, nodes), a tetrahedron with a repeated node or
///   with zero volume (its outward side is undefined), or a face shared by more than two
///   tetrahedra (not a manifold mesh); the message names the tetrahedron (0-based).
BoundaryFaces extract_boundary_faces(std::span<const std::array<int, 4>> tets,
                                     std::span<const double> positions);

/// Boundary faces split into groups.
struct FaceGroups {
  std::vector<int> group;               ///< per face: its group, or -1 when it is in none
  std::vector<std::vector<int>> faces;  ///< per group: its face indices, ascending
  std::vector<int> unassigned;          ///< faces in no group, ascending
  /// Faces whose three nodes lie in more than one of the node sets (classify_faces_by_node_sets
  /// puts them in the first); a non-zero count usually means the sets overlap more than intended.
  long ambiguous = 0;
};

/// Groups by a caller's rule: group_of(face nodes) returns a group in [0, group_count) or -1.
/// @throws InputError when group_of returns anything else (the face is named).
FaceGroups classify_faces(std::span<const std::array<int, 3>> faces, int group_count,
                          const std::function<int(const std::array<int, 3>&)>& group_of);

/// Groups by node sets: a face is in group g when all three of its nodes are in node_sets[g] (the
/// lumen faces are those whose nodes are all lumen nodes). The first matching set wins; faces that
/// match several are counted in `ambiguous`.
/// @param node_count  number of mesh nodes (the sets' indices must lie in [0, node_count))
/// @param node_sets   at most 64 sets of node indices (any order, repeats allowed)
/// @throws InputError for an index out of range or more than 64 sets.
FaceGroups classify_faces_by_node_sets(std::span<const std::array<int, 3>> faces, int node_count,
                                       std::span<const std::vector<int>> node_sets);

}  // namespace urosim::geometry
