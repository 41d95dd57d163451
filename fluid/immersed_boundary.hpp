#pragma once
/// The immersed boundary's forcing loop around the fluid step (thesis 2.4, Eqs 2.53-2.58; Ji et
/// al.'s iterative direct forcing): predict u*, then iterate
///   U^k   = I(u_bar^(k-1) - c grad p^(k-1))            the velocity the correction would leave
///   f^k   = f^(k-1) + D(V - U^k) / dt                  (Eq 2.54, accumulated: multi-direct)
///   u_bar = u* + f^k dt                                (Eq 2.56)
///   p^k   from div u_bar                               (Eq 2.57)
/// until max |V - U^k| falls below the tolerance times the flow's speed (or a cap), then
/// correct with the last p (Eq 2.58). c is the step's correction factor (beta dt / rho, or dt /
/// rho for the incremental pressure of the Crank-Nicolson step, whose loop iterates the
/// increment); p^0 is the last step's, as the thesis starts, and f^0 the last step's force,
/// which predict() takes as a body force (inside the Crank-Nicolson solve, so that a steady
/// state is the discrete steady equations: added after it, the force's nu dt / 2 Lap f would
/// stay, 28% of the centre speed in the channel test at 80 cells). Eq 2.54 as printed takes the
/// force afresh from u* each time, which leaves the slip at the points at (1 - I D) of the first
/// one; accumulating it drives the slip to zero (the test demands 1e-3 of the mean speed).
/// Each p^k goes to the pressure solver's tolerance, or (`single_pass`, the thesis's variant,
/// errata.md) stops after one solver iteration; then the loop's last p is solved to the
/// tolerance before the correction, our reading: otherwise div u^(n+1) keeps that pass's error.
#include <array>
#include <span>
#include <vector>

#include "fluid/ib_transfer.hpp"
#include "fluid/navier_stokes.hpp"

namespace urosim::fluid {

struct IbOptions {
  DeltaKernel kernel = DeltaKernel::kPeskin4;
  double tolerance = 1e-4;  ///< max |V - U| over the flow's speed at which the loop stops
  int max_iterations = 50;  ///< the cap (reported when reached)
  /// The thesis's inner pressure: one solver iteration per forcing iteration "regardless of
  /// convergence"; the step's last solve still goes to the tolerance (div u stays at it).
  bool single_pass = false;
};

struct IbStepResult {
  int iterations = 0;
  double slip = 0;  ///< max |V - U| / speed when the loop stopped
  bool converged = false;
  SolveResult pressure;         ///< the last pressure solve
  int pressure_iterations = 0;  ///< summed over the loop's solves
};

class ImmersedBoundary {
 public:
  /// ns's fields need delta_ghosts(options.kernel) ghost layers.
  ImmersedBoundary(NavierStokes& ns, IbOptions options);
  ~ImmersedBoundary();
  ImmersedBoundary(const ImmersedBoundary&) = delete;
  ImmersedBoundary& operator=(const ImmersedBoundary&) = delete;

  /// The points this rank holds (transfer().patch_of(x) >= 0 for each) and their velocities
  /// V^(n+1) for the next step.
  void set_points(std::vector<IbPoint> points, std::vector<std::array<double, 3>> velocity);
  /// One fluid step with the wall. Collective.
  IbStepResult step(double dt);

  /// Per point, the force per unit mass the wall put on the fluid in the last step (cm/s2): the
  /// point's share of the force on the fluid is density x volume x this.
  const std::vector<std::array<double, 3>>& point_forces() const { return force_; }
  /// The total force on the fluid (dyn), summed over all ranks. Collective.
  std::array<double, 3> total_force() const;
  const IbTransfer& transfer() const { return transfer_; }

 private:
  NavierStokes& ns_;
  IbOptions options_;
  IbTransfer transfer_;
  std::vector<IbPoint> points_;
  std::vector<std::array<double, 3>> velocity_, force_, interpolated_, gradient_, update_;
  std::array<PatchField, 3> spread_;       // D of one iteration's update
  std::array<PatchField, 3> force_field_;  // D(force_): the next predict()'s forcing
};

}  // namespace urosim::fluid
