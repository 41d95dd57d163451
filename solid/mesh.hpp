#pragma once
/// The solid's tetrahedral mesh: reference node positions, elements, and named node and face sets.
#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace urosim::solid {

/// One cross-section of a swept mesh (the ureter, the tube): the node ring that the section-based
/// effects (contraction, intra-abdominal pressure) and diagnostics act on.
struct MeshRing {
  double arc_length = 0;            ///< cm along the centre line (the tube: z)
  std::array<double, 3> centre{};   ///< the centre line's point in the reference state, cm
  std::array<double, 3> tangent{};  ///< unit centre-line tangent, towards increasing arc length
  std::vector<int> nodes;           ///< every node of the section, sorted
  std::vector<int> outer;           ///< its outer-surface nodes, counter-clockwise about tangent
  std::vector<int> lumen;           ///< its lumen nodes, counter-clockwise; lumen[j] of every ring
                                    ///< is the same column j of the structured lumen grid
};

struct TetMesh {
  std::vector<double> x;                 ///< reference positions, 3 per node (cm)
  std::vector<std::array<int, 4>> tets;  ///< node indices; positive volume (right-handed)
  /// Named node sets (sorted, unique indices).
  std::map<std::string, std::vector<int>> node_sets;
  /// Named boundary face sets; each triangle ordered so that its normal points out of the solid.
  std::map<std::string, std::vector<std::array<int, 3>>> face_sets;
  /// Cross-sections in order of arc length; empty for a mesh without sections (a Gmsh file
  /// without ring_NNNN node sets).
  std::vector<MeshRing> rings;

  int num_nodes() const { return static_cast<int>(x.size() / 3); }
  int num_tets() const { return static_cast<int>(tets.size()); }
};

/// The thick-walled circular tube along z, from z = 0 to z = length.
struct TubeSpec {
  double inner_radius = 0.2;  ///< cm
  double outer_radius = 0.3;  ///< cm
  double length = 8.0;        ///< cm
  int around = 32;            ///< elements around the circumference
  int through = 2;            ///< elements through the wall
  int along = 80;             ///< elements along the length
};

/// Structured hexahedra in (theta, r, z), each split into 6 tetrahedra consistently (Kuhn), so
/// faces match across elements. Sets: node and face sets "inner", "outer", "end_lo" (z = 0),
/// "end_hi" (z = length); node set "all"; rings: one per z layer (arc length z, lumen inner).
TetMesh generate_tube(const TubeSpec& spec);

/// Reads Gmsh MSH 4.1 (ASCII or binary): 3D elements of type 4 (tetrahedra) are the mesh; physical
/// groups become sets: a 2D physical group -> face set and node set of that name (faces
/// oriented outward from their tetrahedron), a 3D or 0D/1D group -> node set.
/// Node sets "ring_NNNN" (any group, ordered by their number) become `rings` instead: nodes the
/// set; centre the mean of its nodes' positions (the centre line's point only where the section
/// is symmetric about it, as the star sampled at a multiple of its tips); arc_length the
/// cumulative distance between centres from 0 at the first ring (a chord sum: an offset segment's
/// start and a curve's arc are not kept); tangent from the neighbouring centres (one-sided at the
/// ends); lumen ("lumen", else "inner") and outer ("outer") the ring's nodes in those node sets,
/// counter-clockwise about the tangent, starting on each ring nearest the direction carried over
/// from ring 0's lowest lumen node (so lumen[j] is one column along a swept mesh).
/// @throws InputError for a missing file, a format it cannot read (version named), no tetrahedra,
///   a single ring set, or two rings with the same centre.
TetMesh read_gmsh(const std::filesystem::path& file);

/// Writes Gmsh MSH 4.1 ASCII with the face sets as 2D physical groups, the volume as group
/// "solid" and each ring k as a 0D group "ring_%04d" of point elements (one 0D entity per ring at
/// its centre); other node sets are not written.
void write_gmsh(const std::filesystem::path& file, const TetMesh& mesh);

/// Mesh quality, reported in the summary.
struct MeshQuality {
  double min_altitude = 0;      ///< cm, smallest vertex-to-opposite-face distance
  double min_dihedral_deg = 0;  ///< smallest dihedral angle
  double max_aspect_ratio = 0;  ///< longest edge / smallest altitude
  double total_volume = 0;      ///< cm^3
};

/// Checks every tetrahedron: an inverted (negative volume) or degenerate (volume below 1e-12 of
/// the mean edge cubed) element is an InputError naming the element index (1-based, as Gmsh) and
/// `source` (the file or "generated tube"). Returns the quality figures.
MeshQuality check_mesh(const TetMesh& mesh, const std::string& source);

/// Boundary triangles (faces seen by one tetrahedron only), oriented outward. O(n) by hashing.
std::vector<std::array<int, 3>> boundary_faces(const TetMesh& mesh);

}  // namespace urosim::solid
