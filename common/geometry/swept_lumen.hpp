#pragma once
/// The ureter's lumen as a wall the fluid holds (thesis 4.2-4.3): the cross-section's lumen
/// contour swept along the centre line (swept_surface.hpp), with rings every `element_size` and
/// `around` points per ring, as the solid's generated mesh places its lumen nodes. Its IB points
/// come from the same quad-grid subdivision as the solid's (ib_points.hpp), so a rigid lumen in
/// a fluid-only scene and the solid's lumen in a coupled one are the same surface.
///
/// Inside: a point is in the lumen when its nearest point on the centre line (within the
/// swept segment) is at arc length s and its offset, in the frame at s, lies inside the
/// section's lumen polygon (the ring's own points, the surface the quads join). Between rings
/// the quads are chords of the swept polygon: the two differ by the sagitta of the bend over one
/// ring gap (0.7^2 / (8 x 5) = 0.012 cm on the default line), which only flow-rate cuts see.
#include <array>
#include <filesystem>
#include <optional>
#include <vector>

#include "common/geometry/centerline.hpp"
#include "common/geometry/cross_section.hpp"
#include "common/geometry/swept_surface.hpp"

namespace urosim {
class Node;
}

namespace urosim::geometry {

struct WallSurface;

class SweptLumen {
 public:
  /// @param segment  the arc-length interval of the line the lumen spans (cm)
  /// @param offset   a translation of the whole line (cm): places it in a fluid box
  /// @throws InputError for a bad element size, fewer than 3 points around, a segment off the
  ///   line or a bend tighter than the section's outer extent.
  SweptLumen(Centerline line, const CrossSection& section, double element_size, int around,
             std::array<double, 2> segment, const std::array<double, 3>& offset = {});

  /// Reads centerline (a CSV file, relative to `base_dir`, or `straight` with `length`),
  /// cross_section (cross_section.hpp), element_size (0.7 cm), around (30, Table 4.1's mesh 4),
  /// segment ([s0, s1] cm, the whole line), offset ([x, y, z] cm, 0). Leaves other keys to the
  /// caller (it calls no done()).
  static SweptLumen from_scene(const Node& node, const std::filesystem::path& base_dir);

  /// Points by the quad-grid rule at spacing h, with unit normals out of the lumen (the
  /// direction from the fluid it bounds into the wall).
  WallSurface surface(double h) const;
  /// The same rule in the grid's index space: no sub-triangle edge spans more than `cell[d]`
  /// along axis d (an anisotropic grid's cells, Table 4.2). Areas are the real triangles'.
  WallSurface surface(const std::array<double, 3>& cell) const;
  /// True inside the lumen (see above); points beyond the segment's ends are outside.
  /// `grow` (cm): the lumen's section widened by that distance (its polygon's offset); below 0,
  /// narrowed (the points at least -grow inside its polygon).
  bool contains(const std::array<double, 3>& x, double grow = 0) const;
  /// The arc length of the nearest point on the line for a point inside, else nothing.
  std::optional<double> arc_length_of(const std::array<double, 3>& x, double grow = 0) const;

  const SweptSurface& swept() const { return swept_; }
  const Centerline& line() const { return line_; }
  /// The arc lengths the lumen spans (cm).
  const std::array<double, 2>& segment() const { return segment_; }
  /// The line's position at arc length s, the offset applied (cm).
  std::array<double, 3> centre(double s) const;
  /// The largest distance of the lumen polygon from the line (cm).
  double max_radius() const { return max_radius_; }
  /// Lower and upper corners of the lumen's nodes (cm).
  std::array<std::array<double, 3>, 2> bounds() const { return bounds_; }

 private:
  Centerline line_;
  SweptSurface swept_;
  std::array<double, 2> segment_;
  Eigen::Vector3d offset_;
  std::vector<Eigen::Vector2d> polygon_;  // the lumen's section points (cm), counter-clockwise
  double max_radius_ = 0;
  std::array<std::array<double, 3>, 2> bounds_{};
  // Per ring gap: its nodes' box grown by max_radius_ (the line bows between rings).
  std::vector<std::array<Eigen::Vector3d, 2>> gap_box_;
};

}  // namespace urosim::geometry
