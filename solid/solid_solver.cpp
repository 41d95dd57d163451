#include "solid/solid_solver.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "common/error.hpp"

namespace urosim::solid {

SolidSolver::SolidSolver(const SolidModel& model, std::vector<std::unique_ptr<SolidEffect>> effects,
                         double dt)
    : model_(model), effects_(std::move(effects)), dt_(dt) {
  const std::size_t n = 3 * static_cast<std::size_t>(model.num_nodes());
  state_.x = model.mesh().x;
  state_.v.assign(n, 0.0);
  state_.f_ext.assign(n, 0.0);
  f_int_.assign(n, 0.0);
  f_.assign(n, 0.0);
  for (const auto& e : effects_) {
    if (e->hooks() & kExternalForce) force_effects_.push_back(e.get());
    if (e->hooks() & kConstraint) constraint_effects_.push_back(e.get());
  }
  std::vector<double> ones(n, 1.0);
  for (const auto* e : constraint_effects_)
    e->constrain(ones);
  free_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    free_[i] = ones[i] != 0.0;
}

void SolidSolver::set_velocities(std::span<const double> v) {
  // The energy balance counts the kinetic energy the caller sets as injected (free dofs only,
  // as the step's own kinetic energy).
  const auto mass = model_.mass();
  const auto kinetic = [&] {
    double ke = 0;
    for (std::size_t i = 0; i < state_.v.size(); ++i)
      if (free_[i]) ke += 0.5 * mass[i / 3] * state_.v[i] * state_.v[i];
    return ke;
  };
  const double before = kinetic();
  state_.v.assign(v.begin(), v.end());
  for (const auto* e : constraint_effects_)
    e->impose(state_.x, state_.v, state_.time);
  state_.injected_kinetic_energy += kinetic() - before;
}

void SolidSolver::step(double load_factor) {
  const std::size_t n = f_.size();
  internal_forces(stats_, "internal_forces");
  clamped_total_ += stats_.clamped;
  if (track_) estimate_frequency();
  if (stats_.min_J_element >= 0) {
    const auto& t = model_.mesh().tets[stats_.min_J_element];
    throw RunError(cat("solid: tetrahedron ", stats_.min_J_element + 1, " (nodes ", t[0] + 1, " ",
                       t[1] + 1, " ", t[2] + 1, " ", t[3] + 1, ") inverted (det F = ", stats_.min_J,
                       ") at t = ", state_.time, " s, step ", state_.step,
                       "; the load is too large for the mesh or the time step too long"));
  }
  total_forces(load_factor, state_.f_ext);

  // Central difference with mass-proportional damping c (Eq 2.47 with M a + c M v = f):
  // v(t + dt/2) = ((1 - c dt/2) v(t - dt/2) + dt f / m) / (1 + c dt/2).
  const double c = state_.mass_damping;
  const double a = 1.0 - 0.5 * c * dt_, b = 1.0 / (1.0 + 0.5 * c * dt_);
  const auto mass = model_.mass();
  // Work increments with the midpoint velocity: m (v_new - v_old) = dt (f - c m v_mid) times
  // v_mid is exactly KE(new) - KE(old) = (f_int + f_ext) v_mid dt - c m v_mid^2 dt per dof, so the
  // energy balance closes to round-off (x moves by dt v_new; v_mid is what the update conserves).
  double r2 = 0, e2 = 0, ke = 0, work = 0, work_int = 0, damp = 0;
#pragma omp parallel for schedule(static) reduction(+ : r2, e2, ke, work, work_int, damp)
  for (std::size_t i = 0; i < n; ++i) {
    const double m = mass[i / 3];
    const double v_old = state_.v[i];
    const double v_new = free_[i] ? b * (a * v_old + dt_ * f_[i] / m) : 0.0;
    const double v_mid = 0.5 * (v_old + v_new);
    state_.v[i] = v_new;
    state_.x[i] += dt_ * v_new;
    if (free_[i]) {
      r2 += f_[i] * f_[i];
      e2 += state_.f_ext[i] * state_.f_ext[i];
      ke += 0.5 * m * v_new * v_new;
      work += state_.f_ext[i] * dt_ * v_mid;
      work_int += f_int_[i] * dt_ * v_mid;
      damp += c * m * v_mid * v_mid * dt_;
    }
  }
  for (const auto* e : constraint_effects_) {
    ScopedTimer timer(timers_, e->label());
    e->impose(state_.x, state_.v, state_.time + dt_);
  }
  if (!std::isfinite(r2) || !std::isfinite(ke))
    throw RunError(cat("solid: the solution is not finite at t = ", state_.time, " s, step ",
                       state_.step, "; the time step is too long for the loads or damping"));
  balance_ = {std::sqrt(r2), std::sqrt(e2), ke};
  state_.external_work += work;
  state_.internal_work += work_int;
  state_.damping_work += damp;
  state_.time += dt_;
  last_dt_ = dt_;
  ++state_.step;
}

void SolidSolver::internal_forces(ElementStats& stats, const char* label) {
  ScopedTimer timer(timers_, label);
  model_.internal_forces(state_.x, state_.v, f_int_, stats);
}

void SolidSolver::total_forces(double load_factor, std::span<double> f_ext) {
  std::fill(f_ext.begin(), f_ext.end(), 0.0);
  for (auto* e : force_effects_) {
    ScopedTimer timer(timers_, e->label());
    e->add_forces(state_, state_.time, load_factor, f_ext);
  }
  for (std::size_t i = 0; i < f_.size(); ++i)
    f_[i] = f_int_[i] + f_ext[i];
  for (const auto* e : constraint_effects_) {
    ScopedTimer timer(timers_, e->label());
    e->constrain(f_);
  }
}

std::vector<double> SolidSolver::velocity_now(double load_factor) {
  const std::size_t n = f_.size();
  ElementStats stats;
  internal_forces(stats, "velocity_now");  // not a step: kept out of the per-step cost
  std::vector<double> f_ext(n), v(n, 0.0);
  total_forces(load_factor, f_ext);
  const double c = state_.mass_damping;
  const auto mass = model_.mass();
  for (std::size_t i = 0; i < n; ++i)
    if (free_[i]) v[i] = state_.v[i] + 0.5 * dt_ * (f_[i] / mass[i / 3] - c * state_.v[i]);
  return v;
}

void SolidSolver::track_frequency(bool on) {
  track_ = on;
  f_int_prev_.clear();
  omega_ = 0;
}

void SolidSolver::estimate_frequency() {
  if (f_int_prev_.size() == f_int_.size() && state_.step > 0) {
    const auto mass = model_.mass();
    double num = 0, den = 0;
#pragma omp parallel for schedule(static) reduction(+ : num, den)
    for (std::size_t i = 0; i < f_int_.size(); ++i) {
      if (!free_[i]) continue;
      const double dx = last_dt_ * state_.v[i];  // x(t) - x(t - dt)
      num -= dx * (f_int_[i] - f_int_prev_[i]);
      den += mass[i / 3] * dx * dx;
    }
    if (den > 0 && num > 0) omega_ = std::sqrt(num / den);
  }
  f_int_prev_ = f_int_;
}

RelaxationResult relax(SolidSolver& solver, const RelaxationOptions& o,
                       const std::function<void(const SolidSolver&)>& on_step) {
  RelaxationResult r;
  solver.track_frequency(true);
  const SolidModel& model = solver.model();
  const bool adaptive = o.adaptive_dt && model.material().table.has_value();
  r.min_dt = r.max_dt = solver.dt();
  // Stagnation: over a window of steps after the ramp, the best out-of-balance ratio must fall by
  // half; if it does not, the tolerance lies below what round-off allows and more steps are waste.
  constexpr long kWindow = 20000;
  double best = std::numeric_limits<double>::max(), best_at_window_start = best;
  for (long k = 0; k < o.max_steps; ++k) {
    const double t = solver.state().time;
    const double load = o.ramp > 0 ? std::min(1.0, (t + solver.dt()) / o.ramp) : 1.0;
    solver.step(load);
    if (adaptive) {
      const auto& eps = solver.element_stats().eps_eq;
      const double eps_max = eps.empty() ? 0.0 : *std::max_element(eps.begin(), eps.end());
      const double g = model.material().table->max_modulus_up_to(1.2 * eps_max + 0.02);
      solver.set_dt(o.safety * model.stable_time_step(solver.state().mass_damping, g));
      r.min_dt = std::min(r.min_dt, solver.dt());
      r.max_dt = std::max(r.max_dt, solver.dt());
    }
    if (k % o.estimate_every == 0) {
      const double omega = solver.rayleigh_frequency();
      if (omega > 0) {
        r.omega = omega;
        solver.set_mass_damping(2.0 * omega);  // critical for the participating mode
      }
    }
    if (on_step) on_step(solver);
    const Balance& b = solver.balance();
    r.steps = k + 1;
    r.residual_ratio = b.external > 0 ? b.residual / b.external : b.residual;
    const double work = std::abs(solver.state().external_work);
    if (load >= 1.0 && r.residual_ratio < o.force_tolerance &&
        b.kinetic_energy <= o.kinetic_tolerance * std::max(work, 1e-300)) {
      r.converged = true;
      break;
    }
    if (load >= 1.0) {
      best = std::min(best, r.residual_ratio);
      if (k % kWindow == 0) {
        if (best > 0.5 * best_at_window_start) {
          r.stagnated = true;
          break;
        }
        best_at_window_start = best;
      }
    }
  }
  return r;
}

}  // namespace urosim::solid
