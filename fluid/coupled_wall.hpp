#pragma once
/// The fluid's wall in a coupled run (issue 6): the solid's lumen points, routed to the ranks that
/// own them at every exchange (coupler/fluid_participant.hpp), held by the forcing loop
/// (immersed_boundary.hpp) at the solid's positions and velocities at t_n+1; each point's force
/// on the wall goes back. The solid decides each exchange: the next window's step, or (implicit)
/// the same window again, from its start, saved here. Each point starts its forcing from the
/// force the solid carries for it, so neither the fluid's ranks nor a repeat change the start.
#include <array>
#include <vector>

#include "coupler/fluid_participant.hpp"
#include "fluid/immersed_boundary.hpp"

namespace urosim::fluid {

class CoupledWall {
 public:
  /// The fields of ns need delta_ghosts(options.kernel) ghost layers.
  /// `robin`: the solid sends each point's mass (coupling.robin) and gets the raw forcing back.
  CoupledWall(NavierStokes& ns, IbOptions options, coupler::FluidParticipant& participant,
              bool implicit, bool robin = false);
  /// Collective: the solid's word; for a step or a repeat, the points placed (the state at the
  /// window's start saved, implicit, or restored for a repeat).
  coupler::WindowAction receive();
  /// One fluid step with the wall where the solid put it; the forces go back. Collective.
  IbStepResult step(double dt);
  long points() const;  ///< over all ranks
  /// The total force of the fluid on the wall in the last step (dyn). Collective.
  std::array<double, 3> force_on_wall() const;
  /// max |I(u) - V| over the points (cm/s) in the current field. Collective.
  double max_slip();
  const ImmersedBoundary& ib() const { return ib_; }
  long repeats() const { return repeats_; }
  /// Robin: the smallest (m / a) h / (mu dt) over the points where the wall moves, its mass per
  /// area over the step against the fluid's viscous impedance mu / h (0 before the first step).
  double robin_number() const { return robin_number_; }
  /// The last step's point forces (cm/s2) as the fluid feels them, I(D F) / I(D 1) (see
  /// ImmersedWalls::felt_forces), shifted uniformly so their total is the spread total. Collective.
  std::vector<std::array<double, 3>> felt_forces() const;

 private:
  NavierStokes& ns_;
  ImmersedBoundary ib_;
  coupler::FluidParticipant& participant_;
  bool implicit_, robin_;
  FlowState saved_;
  std::vector<double> area_;  // per point this rank holds (cm2)
  long repeats_ = 0;
  double mass_per_area_ = 0;  // Robin: the smallest over this rank's moving points (g/cm2)
  double robin_number_ = 0;
};

}  // namespace urosim::fluid
