#pragma once
/// The explicit central-difference integrator of Eq 2.47 (the steps listed under it), with
/// optional mass-proportional damping, and the dynamic-relaxation quasi-static solve built on it.
#include <memory>
#include <vector>

#include "common/log.hpp"
#include "solid/effects/solid_effect.hpp"
#include "solid/solid_model.hpp"
#include "solid/solid_state.hpp"

namespace urosim::solid {

/// Out-of-balance figures of the last step, over the free degrees of freedom.
struct Balance {
  double residual = 0;        ///< |f_int + f_ext| (dyn)
  double external = 0;        ///< |f_ext| (dyn)
  double kinetic_energy = 0;  ///< 1/2 sum m v^2 at the half step (erg)
};

class SolidSolver {
 public:
  SolidSolver(const SolidModel& model, std::vector<std::unique_ptr<SolidEffect>> effects,
              double dt);

  /// One step t -> t + dt: internal and external forces at x(t), then v(t + dt/2), x(t + dt).
  /// `load_factor` scales every external load (the quasi-static ramp).
  /// @throws RunError when an element inverts or a value is not finite (naming it).
  void step(double load_factor = 1.0);

  const SolidState& state() const { return state_; }
  /// The velocity at the current time t, v(t - dt/2) plus half of the next step's kick (the
  /// forces at x(t) and the loads at t): the wall's velocity at a coupling window's end, where
  /// the fluid's force at t_n+1 enters (without it the implicit scheme is explicit in that
  /// force at one substep). One force evaluation; the state is unchanged.
  std::vector<double> velocity_now(double load_factor = 1.0);
  /// Restores a saved state (a copy of state()); stepping on is bit-identical.
  void restore(const SolidState& saved) { state_ = saved; }
  void set_mass_damping(double c) { state_.mass_damping = c; }
  void set_velocities(std::span<const double> v);

  double dt() const { return dt_; }
  /// 1 where a dof is not constrained (3 per node).
  std::span<const unsigned char> free_dofs() const { return free_; }
  /// Changes the step from the next step on (dynamic relaxation's fictitious time; the adaptive
  /// step of a table wall, TimeStepControl).
  void set_dt(double dt) { dt_ = dt; }
  const Balance& balance() const { return balance_; }
  const ElementStats& element_stats() const { return stats_; }
  const SolidModel& model() const { return model_; }
  const std::vector<std::unique_ptr<SolidEffect>>& effects() const { return effects_; }
  /// Wall seconds spent per effect label and in "internal_forces".
  const Timers& timers() const { return timers_; }
  /// Element-steps whose equivalent strain fell outside the modulus table.
  long clamped_element_steps() const { return clamped_total_; }

  /// Tracks the Rayleigh quotient of the last increment (dynamic relaxation only; costs a copy
  /// of the internal forces per step).
  void track_frequency(bool on);
  /// omega^2 ~ dx.K dx / dx.M dx over the last increment dx, with K dx = -(f_int(x) - f_int(x -
  /// dx)): Underwood's estimate of the lowest mode still moving (0 before two steps).
  double rayleigh_frequency() const { return omega_; }

 private:
  const SolidModel& model_;
  std::vector<std::unique_ptr<SolidEffect>> effects_;
  std::vector<SolidEffect*> force_effects_;  // per hook, built once
  std::vector<const SolidEffect*> constraint_effects_;
  double dt_;
  SolidState state_;
  std::vector<double> f_int_, f_;
  std::vector<unsigned char> free_;  // 1 where the dof is not constrained
  ElementStats stats_;
  Balance balance_;
  Timers timers_;
  long clamped_total_ = 0;
  void estimate_frequency();
  // f_int_ at the current state (timed under `label`); then the loads at the current
  // time into f_ext and their constrained sum with f_int_ into f_: what a step and
  // velocity_now() both need.
  void internal_forces(ElementStats& stats, const char* label);
  void total_forces(double load_factor, std::span<double> f_ext);
  bool track_ = false;
  double last_dt_ = 0;  // the step that produced the current positions
  std::vector<double> f_int_prev_;
  double omega_ = 0;
};

/// Dynamic relaxation: the load ramped over `ramp`, mass-proportional damping 2 omega with omega
/// re-estimated every `estimate_every` steps (rayleigh_frequency), converged when the
/// out-of-balance force is below `force_tolerance` of the external force and the kinetic energy
/// below `kinetic_tolerance` of the external work.
struct RelaxationOptions {
  double ramp = 0;
  double force_tolerance = 1e-6;
  double kinetic_tolerance = 1e-12;
  long max_steps = 1000000;
  int estimate_every = 20;
  /// With a modulus table and dt auto: the fictitious step follows the stiffest modulus in use
  /// (the table's largest G up to 1.2 x the largest equivalent strain + 0.02), times `safety`.
  /// Equilibrium does not depend on the fictitious dynamics; dynamic runs never do this.
  bool adaptive_dt = false;
  double safety = 0.9;
};

struct RelaxationResult {
  bool converged = false;
  bool stagnated = false;  ///< the out-of-balance force stopped falling (round-off floor)
  long steps = 0;
  double residual_ratio = 0;      ///< |r| / |f_ext| at the end
  double omega = 0;               ///< last estimate of the lowest participating mode (rad/s)
  double min_dt = 0, max_dt = 0;  ///< the fictitious steps taken (s)
};

/// Runs dynamic relaxation from the solver's current state. `on_step` (may be empty) is called
/// after every step (progress, time series).
RelaxationResult relax(SolidSolver& solver, const RelaxationOptions& options,
                       const std::function<void(const SolidSolver&)>& on_step);

}  // namespace urosim::solid
