#pragma once
/// The solid's side of the coupled run (preCICE-style: initialize, advance, finalize). Per
/// window t_n -> t_n+1 the solid takes its N substeps under history(), then advance() gives the
/// coupler the IB points' positions at t_n+1:
/// - explicit: they go to the fluid with their velocity then (Eq 2.50's desired velocity; the
///   window's mean velocity instead, with the force interpolated over the window, made the
///   added mass's two-step mode grow 2-3.5x a step on the small tube), the fluid's force at
///   t_n+1 comes back and loads the next window, held or extrapolated;
/// - implicit: the solid's positions and velocities G(X~) for the fluid's last estimate X~ are
///   relaxed together (IQN-ILS or Aitken) into the next estimate, until max |G(X~) - X~| over X
///   and V dt falls below the tolerance times the largest displacement since t_0 (or a cap);
///   until then
///   advance() returns false and the solid restores its state at t_n and runs the window again
///   under the force interpolated between F_n and the fluid's latest.
#include <optional>
#include <vector>

#include "coupler/aitken_relaxation.hpp"
#include "coupler/coupling_clock.hpp"
#include "coupler/coupling_options.hpp"
#include "coupler/force_history.hpp"
#include "coupler/lumen_outline.hpp"
#include "coupler/point_router.hpp"
#include "coupler/quasi_newton.hpp"
#include "coupler/window_action.hpp"

namespace urosim::coupler {

/// Per run: how the windows went.
struct WindowStats {
  long windows = 0;
  long iterations = 0;         ///< fluid steps taken, over all windows
  int max_iterations = 0;      ///< in one window
  long capped = 0;             ///< implicit windows that stopped at max_iterations
  double max_residual = 0;     ///< implicit: the largest |G(X~) - X~| / scale a window ended at
  double spread_mismatch = 0;  ///< max over windows of |sum F - total the fluid spread| / |.|
  // The window accepted last: its fluid steps, the residual it ended at (implicit; 0 explicit)
  // and whether it stopped at the cap (coupling.csv's row).
  int last_iterations = 0;
  double last_residual = 0;
  bool last_capped = false;
};

class SolidParticipant {
 public:
  SolidParticipant(const Partner& partner, const CouplingOptions& options,
                   const CouplingClock& clock);
  /// Collective: the fluid's spacing, which sizes the IB points, and the offset into the wall it
  /// wants them at, and whether it measures the lumen (then set_lumen() before each advance()).
  WallRequest connect();
  bool wants_lumen() const { return request_.lumen_each_window; }
  /// The lumen at the end of the window whose points advance() sends next.
  void set_lumen(LumenState state) { lumen_ = std::move(state); }
  /// Collective: the points at t_0, at rest, to the fluid with the lumen's node grid (`outline`,
  /// its points set here from x), then the fluid's ownership back. `ids` and `areas` are kept;
  /// `x` is 3 per point (cm).
  void initialize(std::vector<long> ids, std::vector<double> areas, const std::vector<double>& x,
                  LumenOutline outline);
  /// Under coupling.robin: the wall's mass at each point (g), sent with every exchange.
  void set_point_masses(std::vector<double> masses);
  /// The window's force on the wall at the points (3 per point, dyn): FluidLoad samples it.
  const ForceHistory& history() const { return history_; }
  /// The window under way (0 first).
  long window() const { return stats_.windows; }
  /// After the window's substeps: the points at t_n+1 and their velocities then (3 per point,
  /// cm and cm/s; the last substep's). Collective.
  /// @return true when the window is done; false: restore the state saved at t_n and run the
  ///   window's substeps again.
  bool advance(const std::vector<double>& x_end, const std::vector<double>& v_end);
  /// Collective: tells the fluid the run is over (after a completed window).
  void finalize();
  /// The force at the points at the last window's end (3 per point, dyn on the wall).
  const std::vector<double>& last_force() const { return f_end_; }
  const WindowStats& stats() const { return stats_; }

 private:
  void send(WindowAction action, const std::vector<double>& y);  // y: X, then V dt
  void receive();                                                // into f_end_

  const Partner& partner_;
  WallRequest request_;
  LumenState lumen_;
  CouplingOptions options_;
  CouplingClock clock_;
  std::optional<Ownership> ownership_;  // from initialize()
  PointRouter router_;
  ForceHistory history_;
  std::optional<AitkenRelaxation> aitken_;  // the scene's acceleration, one of the two
  std::optional<QuasiNewton> quasi_newton_;
  std::vector<long> ids_;
  std::vector<double> areas_;
  std::vector<double> masses_;           // per point (g), Robin only
  std::vector<double> f_raw_;            // Robin: the fluid's unfiltered forcing at the points
  std::vector<double> x_ref_;            // X at t_0
  std::vector<double> estimate_;         // the fluid's current (X~, V~ dt)
  std::vector<double> f_start_, f_end_;  // the fluid's force at t_n and its latest at t_n+1
  int iteration_ = 0;                    // in this window
  WindowStats stats_;
};

}  // namespace urosim::coupler
