#pragma once
/// The fluid's side of the coupled run (preCICE-style: connect for the solid's lumen, initialize,
/// then per exchange receive the points and what to do with them, step, send the forces). The solid
/// decides each exchange (window_action.hpp): kStep, the last step stands and the next window's is
/// due; kRepeat, the implicit scheme wants the window again from its start; kFinish, the run is
/// over.
#include <array>
#include <vector>

#include "coupler/lumen_outline.hpp"
#include "coupler/point_router.hpp"
#include "coupler/window_action.hpp"

namespace urosim::coupler {

class FluidParticipant {
 public:
  explicit FluidParticipant(const Partner& partner) : partner_(partner), router_(partner) {}
  /// Collective, before the fluid lays out its grid: tells the solid the spacing and the offset
  /// into the wall it wants the points at; the solid's lumen at t_0 comes back.
  LumenOutline connect(const WallRequest& request);
  /// Collective: the fluid's ownership (its ranks' boxes) to the solid.
  void initialize(const Ownership& ownership);
  /// Collective: the solid's word and, unless kFinish, this rank's points (ascending by id),
  /// and the lumen's state when connect() asked for it.
  WindowAction receive(std::vector<RoutedPoint>& points);
  /// The solid's lumen as it was for the fluid's last step (after the first exchange; the
  /// outline's at t_0 before it), when connect() asked for it (WallRequest::lumen_each_window).
  const LumenState& stepped_lumen() const { return stepped_; }
  /// Collective: each received point's force on the wall (dyn), in receive()'s order. `spread`:
  /// the total force the fluid's forcing put on the fluid in the step (dyn, over all ranks); it
  /// goes first, so the solid checks that what arrives is what the fluid felt, reversed.
  /// `raw` (the Robin coupling only, on every rank or none): the forcing's own values on the
  /// wall, unfiltered, which the solid carries back as the next step's start and reference.
  void send_forces(const std::vector<std::array<double, 3>>& on_wall,
                   const std::array<double, 3>& spread,
                   const std::vector<std::array<double, 3>>* raw = nullptr);

 private:
  const Partner& partner_;
  PointRouter router_;
  bool lumen_each_window_ = false;
  LumenState stepped_, next_;  // the lumen of the last step taken, of the one to take
};

}  // namespace urosim::coupler
