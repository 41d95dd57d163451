#pragma once
/// The fluid's walls without a solid: the rigid and prescribed walls a scene names
/// (fluid/effects/), placed at each new time and handed, rank by rank, to the forcing loop
/// (immersed_boundary.hpp). Every rank places every point of a kinematic wall (a few flops a
/// point) and keeps the ones the ownership rule gives it, so points move between ranks as the
/// wall moves; the last force of a point that changes rank goes with it (its old and new
/// owners both know it moves, so each pair of ranks exchanges exactly those, in id order), and
/// the predictor does not depend on the decomposition. A lumen force (a pressure gradient on the
/// lumen only) is a face field rebuilt from the walls' lumens each step they move.
#include <array>
#include <vector>

#include "fluid/effects/wall.hpp"
#include "fluid/immersed_boundary.hpp"

namespace urosim::fluid {

class ImmersedWalls {
 public:
  /// The fields of ns need delta_ghosts(options.kernel) ghost layers. Places the walls at the
  /// current time.
  /// @throws InputError when a point lies outside the fluid's cells (outside the box, or in a
  ///   removed block), naming the wall and the point.
  ImmersedWalls(NavierStokes& ns, IbOptions options, std::vector<Wall> walls);
  ~ImmersedWalls();
  ImmersedWalls(const ImmersedWalls&) = delete;
  ImmersedWalls& operator=(const ImmersedWalls&) = delete;

  /// One fluid step to t + dt with the walls where they are at t + dt and moving at their
  /// velocity then (V^(n+1) of Eq 2.50). Collective.
  IbStepResult step(double dt);

  const std::vector<Wall>& walls() const { return walls_; }
  const IbTransfer& transfer() const { return ib_.transfer(); }
  const Timers& timers() const { return ib_.timers(); }
  long points() const;            ///< over all walls
  double max_wall_speed() const;  ///< cm/s over the run

  /// The force of the fluid on wall w (dyn): minus the force its points put on the fluid in the
  /// last step. Collective.
  std::array<double, 3> force_on(int w) const;
  /// The flow rate (cm3/s) through the face plane normal to wall w's axis nearest `at`, over
  /// the faces inside its lumen only at the current time. Collective.
  double lumen_flow_rate(int w, double at) const;
  /// Wall shear stress on wall w (dyn/cm2): the tangential part of the traction its points
  /// carry, -rho W F / A (the force on the wall per its area, which is the jump of the fluid's
  /// traction across it: the shear stress where the fluid beyond is at rest). Collective.
  struct ShearStress {
    double max = 0, mean = 0;  ///< over the points; the mean weighted by area
  };
  ShearStress wall_shear_stress(int w) const;
  /// The point forces (cm/s2, this rank's points) as the fluid feels them: I(D F) / I(D 1) per
  /// component. Points denser than the kernel resolves can carry force patterns D maps to
  /// (nearly) nothing; the forcing loop's updates (V - U) / dt leave such a part in F that grows
  /// as 1 / dt and never decays (the IB pipe at 16 cells across: its mean shear stress read from
  /// F was 0.28, 10 and 22 dyn/cm2 at dt 10 ms, 0.16 ms explicit and 0.1 ms; G R / 2 = 0.25).
  /// The filter keeps what reaches the fluid: a uniform traction unchanged, that part dropped.
  /// The wall's shear stress is read from these. Collective.
  std::vector<std::array<double, 3>> felt_forces() const;
  /// max |I(u) - V| over the points (cm/s) in the current field: how well the wall holds.
  /// Fills u's ghosts. Collective.
  double max_slip();

 private:
  void place(double t);
  void build_lumen_force(double t);
  NavierStokes& ns_;
  ImmersedBoundary ib_;
  std::vector<Wall> walls_;
  std::vector<long> offset_;                   // the first global id of each wall
  std::vector<int> wall_of_;                   // per point this rank holds
  std::vector<double> area_;                   // per point this rank holds (cm2)
  std::vector<std::array<double, 3>> normal_;  // per point this rank holds
  std::vector<int> owner_;  // per global point: the rank that held it last step (-1: none)
  bool moving_ = false, lumen_forced_ = false;
  std::array<PatchField, 3> lumen_force_;  // cm/s2; allocated only when a wall has one
  std::array<PatchField, 3> damping_;      // 1/s outside the lumens; only with a drag
};

}  // namespace urosim::fluid
