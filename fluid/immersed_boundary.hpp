#pragma once
/// The immersed boundary's forcing loop around the fluid step (thesis 2.4, Eqs 2.53-2.58; Ji et
/// al.'s iterative direct forcing): predict u*, then iterate
///   U^k   = I(u_bar^(k-1) - c grad p^(k-1))            the velocity the correction would leave
///   f^k   = f^(k-1) + D(V - U^k) / dt                  (Eq 2.54, accumulated: multi-direct)
///   u_bar = u* + f^k dt                                (Eq 2.56)
///   p^k   from div u_bar                               (Eq 2.57)
/// until the slip max |V - U^k|, or the change the iteration makes to it, max |U^k - U^(k-1)|
/// (points denser than the kernel resolves leave a slip no force removes), falls below the
/// tolerance times the flow's speed (or a cap, reported), then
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

/// How the step finds its force: the thesis's fixed-point loop (multi-direct forcing), or hypre's
/// conjugate gradient on the same equations (each iteration the same spread, pressure solve and
/// interpolation), which a moving wall needs: the loop removes the slip normal to a wall that
/// pushes the fluid by about 1% an iteration (the force must build the pressure jump across it).
enum class IbMethod { kMultiDirect, kConjugateGradient };

/// The scene's names: multi_direct, conjugate_gradient; "auto" (the default) takes the
/// conjugate gradient when a wall moves and the loop, cheaper and tighter at the points, when
/// all are at rest (fluid_setup.cpp).
IbMethod ib_method(const std::string& name);

struct IbOptions {
  DeltaKernel kernel = DeltaKernel::kPeskin4;
  double tolerance = 1e-4;  ///< slip or change over the flow's speed at which the loop stops
  int max_iterations = 50;  ///< the cap (reported when reached)
  /// The thesis's inner pressure: one solver iteration per forcing iteration "regardless of
  /// convergence"; the step's last solve still goes to the tolerance (div u stays at it).
  bool single_pass = false;
  IbMethod method = IbMethod::kMultiDirect;
  /// Half distribution (HD, ib_transfer.hpp): each point spreads to its wall's side only. The
  /// thesis takes the full one (FD) for its slow urine; HD was proposed for high Reynolds
  /// numbers.
  bool half_distribution = false;
};

struct IbStepResult {
  int iterations = 0;
  double slip = 0;    ///< max |V - U| / speed when the loop stopped
  double change = 0;  ///< max |U^k - U^(k-1)| / speed, the last iteration's change
  bool converged = false;
  /// Conjugate gradient: stopped short of the tolerance where the residual stopped falling (the
  /// slip floor of points denser than the kernel resolves), before the cap.
  bool stalled = false;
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

  /// The points this rank holds (transfer().patch_of(x) >= 0 for each), their stable ids and
  /// their velocities V^(n+1) for the next step. A point keeps its last force (the predictor's
  /// guess) by id while it stays on this rank; one that arrives from another starts from zero.
  /// New positions re-spread the last forces there, so the forcing predict() takes is always
  /// D of the points' forces (plus the body forcing): what the fluid feels is what they carry.
  /// `forces`, when given, replaces that by-id carry: the caller has brought the last forces of
  /// the points that changed rank (ImmersedWalls does).
  void set_points(std::vector<IbPoint> points, std::vector<long> ids,
                  std::vector<std::array<double, 3>> velocity,
                  std::vector<std::array<double, 3>> forces = {});
  /// The Robin condition (a coupled wall, coupling.robin), after set_points: at each point the
  /// velocity the forcing meets is V - dt give (F - reference), `give` = rho W / m (the fluid's
  /// mass at the point over the wall's) and `reference` the forcing (cm/s2) V was computed
  /// under: the wall gives way to the force's change as its own mass would. Conjugate gradient
  /// only; empty vectors: the plain condition.
  void set_robin(std::vector<double> give, std::vector<std::array<double, 3>> reference);
  /// A fixed force per unit mass (cm/s2) on the faces, added to the wall's in every predict()
  /// (a lumen-only pressure gradient); nullptr for none. Kept by pointer.
  void set_body_forcing(const std::array<PatchField, 3>* f);
  /// One fluid step with the wall. Collective.
  IbStepResult step(double dt);

  /// Per point, the force per unit mass the wall put on the fluid in the last step (cm/s2): the
  /// point's share of the force on the fluid is density x volume x this.
  const std::vector<std::array<double, 3>>& point_forces() const { return force_; }
  const std::vector<IbPoint>& points() const { return points_; }
  const std::vector<std::array<double, 3>>& velocities() const { return velocity_; }
  const std::vector<long>& ids() const { return ids_; }
  /// The point forces (cm/s2, this rank's points) as the fluid feels them, I(D F) / I(D 1) per
  /// component: the part of F that D maps to (nearly) nothing is dropped (ImmersedWalls::
  /// felt_forces says why). Collective.
  std::vector<std::array<double, 3>> felt_forces() const;
  /// max |I(u) - V| over the points (cm/s) in the current field. Fills u's ghosts. Collective.
  double max_slip();
  /// The total force on the fluid (dyn), summed over all ranks. Collective.
  std::array<double, 3> total_force() const;
  const IbTransfer& transfer() const { return transfer_; }
  const IbOptions& options() const { return options_; }
  /// Wall seconds in the transfer (interpolation, spreading, the stencils), apart from the
  /// pressure solves the loop calls: "ib_transfer".
  const Timers& timers() const { return timers_; }

 private:
  /// I(u_bar) and I(grad p) at the points, into interpolated_ and gradient_.
  void interpolate_both();
  void krylov_step(double dt, double speed, IbStepResult& result);
  /// force_field_ += D(values), and u += dt D(values) (dt 0: the forcing only).
  void add_spread(const std::vector<std::array<double, 3>>& values, double dt);
  NavierStokes& ns_;
  IbOptions options_;
  IbTransfer transfer_;
  std::vector<IbPoint> points_;
  IbTransfer::Stencils stencils_;  // the points' kernels, made once per set_points
  std::vector<long> ids_;
  bool respread_ = true;  // force_field_ is out of date with the points or the body forcing
  const std::array<PatchField, 3>* body_ = nullptr;
  std::vector<std::array<double, 3>> velocity_, force_, interpolated_, gradient_, update_;
  std::vector<double> give_;  // Robin: rho W / m per point (empty: none)
  std::vector<std::array<double, 3>> reference_;
  std::array<PatchField, 3> spread_;       // D of one iteration's update
  std::array<PatchField, 3> force_field_;  // D(force_) + body_: the next predict()'s forcing
  Timers timers_;
};

}  // namespace urosim::fluid
