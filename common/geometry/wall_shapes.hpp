#pragma once
/// Walls for immersed-boundary scenes without a solid (a tube, a square duct, a plane channel, a
/// cylinder, a sphere, and the ureter's lumen of swept_lumen.hpp), as point sets by the same
/// spacing rule as the solid's lumen points (ib_points.hpp: sub-triangle edges at most h, one point
/// per sub-triangle with its area). The flat sub-triangles' centroids lie a little inside a curved
/// surface; each point is moved onto the exact surface along its normal and its area scaled by the
/// same move (the ratio of radii, squared on the sphere), so the points sit where the wall is at
/// every resolution. Normals point from the fluid the wall bounds into the wall: outward for a
/// tube, a duct and a channel (the lumen is inside), inward for a cylinder and a sphere (the fluid
/// is outside): the direction of the global retraction (fluid/wall_effect.hpp) and of the wall
/// shear stress's sign.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "common/geometry/ib_points.hpp"
#include "common/geometry/swept_lumen.hpp"

namespace urosim::geometry {

struct WallShape {
  enum class Kind { kTube, kDuct, kChannel, kCylinder, kSphere, kUreter };
  Kind kind = Kind::kTube;
  /// Tube, duct, cylinder: the axis (0, 1, 2 for x, y, z). Channel: the planes' normal.
  int axis = 2;
  /// A point on the axis (tube, duct, cylinder), the sphere's centre, or the channel's middle
  /// plane (centre[axis]).
  std::array<double, 3> centre{};
  /// Tube, cylinder, sphere: the radius; duct: half the side; channel: half the gap (cm).
  double radius = 0;
  /// The box the wall spans (cm): a tube, duct or cylinder runs along its axis from
  /// box[axis][0] to box[axis][1]; a channel's planes cover the box across.
  std::array<std::array<double, 2>, 3> box{};
  /// kUreter: the swept lumen (axis: the direction its line mostly runs; radius: its largest
  /// distance from the line). Shared: the wall, its lumen test and the boundary regions read it.
  std::shared_ptr<const SweptLumen> lumen;
  /// kUreter: the spacing per axis (cm; 0: the make_wall h on every axis).
  std::array<double, 3> cell{};
};

std::vector<std::string> wall_shape_names();  ///< tube, duct, channel, cylinder, sphere, ureter
WallShape::Kind wall_shape_kind(const std::string& name);

/// The points of a shape and their unit normals (3 per point, from the fluid into the wall).
struct WallSurface {
  IbPointSet points;
  std::vector<double> normal;
};

/// Points no more than h apart (sub-triangle edges, after the move onto the surface).
/// @throws InputError for a non-positive radius or h, or an empty span.
WallSurface make_wall(const WallShape& shape, double h);

/// True where x lies in the fluid the wall encloses: inside a tube or duct (within its span),
/// between a channel's planes, inside the ureter's lumen; never for a cylinder or a sphere (their
/// fluid is outside, unbounded).
/// `grow` (cm) widens the lumen across its axis by that much (not along it); below 0, narrows it.
bool in_lumen(const WallShape& shape, const std::array<double, 3>& x, double grow = 0);

}  // namespace urosim::geometry
