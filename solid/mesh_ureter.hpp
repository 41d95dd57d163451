#pragma once
/// The ureter's wall mesh (thesis 4.2.2): a constant cross-section swept along the centre line with
/// a fixed longitudinal spacing, the wall between lumen and outer contour filled with structured
/// hexahedra, each split into 6 tetrahedra. The five resolutions of Table 4.1 pick the points per
/// section.
#include <array>
#include <optional>
#include <span>
#include <string>

#include "common/geometry/centerline.hpp"
#include "common/geometry/cross_section.hpp"
#include "solid/mesh.hpp"

namespace urosim::solid {

/// One row of Table 4.1 and the structured section that stands in for it: `around` points on each
/// contour times `layers` node layers through the wall, close to the table's nodes per section.
struct UreterResolution {
  const char* name;             ///< "mesh1" .. "mesh5"
  int around;                   ///< points around each contour
  int layers;                   ///< node layers through the wall, lumen and outer included
  int table_nodes_per_section;  ///< Table 4.1, "number of nodes in cross section"
  int table_nodes;              ///< Table 4.1, nodes of the whole mesh
  int table_elements;           ///< Table 4.1, tetrahedra of the whole mesh
  int nodes_per_section() const { return around * layers; }
};

/// The five rows of Table 4.1, mesh1 (finest) to mesh5.
std::span<const UreterResolution> ureter_resolutions();
/// The row called `name`. @throws InputError naming it and listing mesh1 .. mesh5.
const UreterResolution& ureter_resolution(const std::string& name);

/// What generate_ureter builds. Defaults: the thesis's Mesh 4 section (Table 4.1) of the star lumen
/// (2 mm^2, 5 tips) in a 0.25 cm circle, on a straight 6 cm line.
struct UreterMeshSpec {
  geometry::CrossSection section = geometry::CrossSection::star();
  geometry::Centerline centerline = geometry::Centerline::straight(6.0);
  /// Longitudinal element size (cm): rings at uniform arc lengths no further apart than this.
  double element_size = 0.7;  // Table 4.1
  /// Arc-length interval [s0, s1] (cm) of the line to mesh; nullopt: the whole line.
  std::optional<std::array<double, 2>> segment;
  /// The Table 4.1 row the section counts came from, or "custom"; reported, not used.
  std::string resolution = "mesh4";
  int around = 30;  ///< points around each contour, >= 3
  int layers = 2;   ///< node layers through the wall (2: one element through), >= 2
};

/// The arc-length interval the spec meshes: its segment, or [0, line length].
std::array<double, 2> ureter_segment(const UreterMeshSpec& spec);

/// The ureter wall as tetrahedra.
///
/// Rings k = 0..R-1 at uniform arc lengths over the segment (SweptSurface::uniform_rings), each
/// with `around` points j (counter-clockwise about the tangent, the section's own sampling) on
/// `layers` layers l (wall fraction t = l / (layers - 1), 0 the lumen, SweptSurface::layer).
/// Node (k, l, j) is (k * layers + l) * around + j. Hexahedra (k..k+1, l..l+1, j..j+1, j
/// periodic) are cut into 6 tetrahedra by the Kuhn split of generate_tube, so faces match, also
/// across the wrap; every tetrahedron has positive volume.
///
/// Sets: node and face sets "lumen", "outer", "end_proximal" (ring 0), "end_distal" (ring R-1),
/// faces oriented out of the solid, each boundary face in exactly one; node set "all". rings[k]:
/// the line's arc length, point and tangent at ring k, its nodes (sorted), outer and lumen nodes
/// in contour order (lumen[j] is column j on every ring).
/// @throws InputError for a bend tighter than the section's outer extent (its arc length named),
///   a segment off the line, element_size <= 0, around < 3, layers < 2, or a 32-bit overflow;
///   messages name the UreterMeshSpec field.
TetMesh generate_ureter(const UreterMeshSpec& spec);

}  // namespace urosim::solid
