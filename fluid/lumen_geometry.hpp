#pragma once
/// What the lumen diagnostics (lumen_diagnostics.hpp) ask of a lumen: where along it a point of
/// the fluid lies, if it lies inside; whether it lies in the lumen's core; where its centre line
/// runs; whether it moves. A wall of the fluid's own (immersed_walls.hpp) answers for its lumen,
/// the solid's lumen of a coupled run (solid_lumen.hpp) for its.
#include <array>
#include <optional>
#include <vector>

namespace urosim::fluid {

struct LumenPlace {
  double axial = 0;                 ///< cm along the lumen's axis (arc length on a curved one)
  std::array<double, 3> tangent{};  ///< the axis's unit direction there
  bool core = false;                ///< farther than place()'s inset from the wall
};

class LumenGeometry {
 public:
  virtual ~LumenGeometry() = default;
  /// The axial coordinate's extent (cm).
  virtual std::array<double, 2> range() const = 0;
  /// Points on the centre line at most h apart and their axial coordinates, at time t.
  virtual void centre_line(double h, double t, std::vector<std::array<double, 3>>& x,
                           std::vector<double>& axial) const = 0;
  /// Where x lies along the lumen, when it lies in the lumen at time t, and whether in the
  /// lumen shrunk by `inset` (cm) too: one search answers both.
  virtual std::optional<LumenPlace> place(const std::array<double, 3>& x, double t,
                                          double inset) const = 0;
  virtual bool moves() const = 0;
  /// The grid direction of a straight axis, or -1 for a curved one.
  virtual int along() const = 0;
};

}  // namespace urosim::fluid
