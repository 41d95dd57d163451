#pragma once
/// A wall of immersed-boundary points that the fluid carries without a solid process: the
/// fluid-side effects `rigid_wall` (a surface at rest) and `prescribed_wall` (a surface that
/// moves by a law, common/geometry/wall_motion.hpp). Both are a shape from
/// common/geometry/wall_shapes.hpp, and a prescribed wall moves its points along their normals
/// only: a point keeps its place along the axis, as the wall's material would under a radial
/// law. Its reference points are made at the law's largest radius, and no further apart than
/// the spacing over sqrt(1 + max slope^2), so no two neighbours drift more than the spacing
/// apart at any time.
///
/// The global retraction: every point sits `retraction` x h beyond the wall along its normal
/// (into the wall, away from the fluid it bounds), h the smallest fluid cell size. The kernel
/// smears a thin wall over about two cells each way, and the no-slip the forcing loop imposes at
/// the points acts a fraction of a cell inside the fluid; the retraction moves it back onto the
/// wall (Breugem 2012 retracts by 0.3 h for a sphere). One value for every scene and resolution
/// (kDefaultRetraction); the areas stay the wall's own. The half distribution spreads the force
/// on the wall's side only, so nothing smears the no-slip into the fluid and its default is 0
/// (kHalfDistributionRetraction; the IB pipe at 32 cells across: flow 1.2% low at 0, 8% high at
/// 0.4).
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "common/geometry/wall_motion.hpp"
#include "common/geometry/wall_shapes.hpp"

namespace urosim::fluid {

/// The global retraction's default, a share of the smallest cell size.
inline constexpr double kDefaultRetraction = 0.4;
inline constexpr double kHalfDistributionRetraction = 0.0;

/// A wall's points at one time, alike on every rank (ids are the indices).
struct WallState {
  std::vector<std::array<double, 3>> x, v, normal;  ///< cm, cm/s, unit (fluid to wall)
  std::vector<double> area;                         ///< cm^2
};

class Wall {
 public:
  /// @param spacing     the points' largest spacing (cm), at most the fluid's h
  /// @param retraction  the move into the wall (cm)
  /// @param law         nullptr for a wall at rest; else tube and channel shapes only
  /// @param along       the axis s runs along (a tube's axis; for a channel, one of the planes'
  ///                    two directions)
  /// @param lumen_force a force density (dyn/cm3) on the fluid inside the wall only: a
  ///                    pressure gradient that drives the lumen and not the fluid around it
  Wall(std::string label, geometry::WallShape shape, double spacing, double retraction,
       std::unique_ptr<geometry::WallLaw> law, int along, std::array<double, 3> lumen_force);

  const std::string& label() const { return label_; }
  const geometry::WallShape& shape() const { return shape_; }
  const geometry::IbPointStats& stats() const { return surface_.points.stats; }
  /// The reference points (at the law's largest radius for a moving wall), before the
  /// retraction.
  const geometry::WallSurface& reference() const { return surface_; }
  long size() const { return surface_.points.size(); }
  bool moves() const { return law_ != nullptr; }
  const geometry::WallLaw* law() const { return law_.get(); }
  int along() const { return along_; }
  const std::array<double, 3>& lumen_force() const { return lumen_force_; }
  /// The relaxation time (s) of a drag on the fluid outside this wall's lumen, which stands for
  /// the wall's tissue there (the fluid box covers it); 0: none. A wall of IB points leaks: a
  /// normal slip a fraction eps of the lumen's speed passes 2 L / r eps of its flow through a
  /// lumen of length L and radius r (650 eps for the ureter), and the fluid around, at rest or
  /// not, is a parallel path of far lower resistance. The drag closes it.
  /// It starts `outside_offset()` cells beyond the wall (across its axis): 0 closes the bypass
  /// best and shifts the wall inward (the kernel's outer half is held); 3 keeps the IB's own
  /// wall and leaves a shell that still carries a bypass (README).
  double outside_relaxation() const { return outside_relaxation_; }
  double outside_offset() const { return outside_offset_; }
  void set_outside_drag(double tau, double offset_cells) {
    outside_relaxation_ = tau;
    outside_offset_ = offset_cells;
  }

  /// Positions, velocities, normals and areas at time t.
  void place(double t, WallState& out) const;
  /// In the fluid the wall encloses at time t (geometry::in_lumen for a wall at rest), the lumen
  /// widened by `grow` (cm) across its axis.
  bool in_lumen(const std::array<double, 3>& x, double t, double grow = 0) const;
  /// The fastest point over the run (cm/s): 0 at rest.
  double max_speed() const;

 private:
  std::string label_;
  geometry::WallShape shape_;
  geometry::WallSurface surface_;
  double retraction_;
  std::unique_ptr<geometry::WallLaw> law_;
  int along_;
  std::array<double, 3> lumen_force_;
  double outside_relaxation_ = 0, outside_offset_ = 0;
};

}  // namespace urosim::fluid
