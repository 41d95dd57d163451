#pragma once
/// The step of a dynamic run with `solid_dt: auto`. A linear wall keeps one step, the limit of
/// SolidModel::stable_time_step. A modulus table's last row can be far stiffer than anything a run
/// reaches (the Fung wall: G rises 25x from eps 0.3 to 0.4), so its step follows the stiffest
/// modulus in use, element by element: each element's limit takes its own smallest altitude and
/// the table's largest G up to 1.2 x its equivalent strain + 0.02 (the margin stands in for the
/// tangent modulus, which on the Fung wall is up to 7x the secant one), and the step is the
/// smallest of them, every step; it grows by at most 1% a step and shrinks at once. The most
/// strained elements are seldom the thinnest: on the quick ch5 scene this takes 30% fewer steps
/// than the stiffest G on the thinnest element.
/// Central differences with a varying step stay second order when it varies slowly, and the
/// energy balance stays exact (each step's work uses its own dt).
#include <algorithm>
#include <limits>

#include "solid/solid_model.hpp"

namespace urosim::solid {

class TimeStepControl {
 public:
  /// `effects_limit`: the smallest SolidEffect::stable_time_step (s); `adaptive`: a table wall with
  /// dt auto in a dynamic run.
  TimeStepControl(const SolidModel& model, double effects_limit, double safety, double mass_damping,
                  bool adaptive)
      : model_(model),
        effects_limit_(effects_limit),
        safety_(safety),
        c_(mass_damping),
        adaptive_(adaptive && model.material().table.has_value()) {}

  bool adaptive() const { return adaptive_; }
  /// The first step (s).
  double initial() const { return limit(0.0); }
  /// The shear modulus the first step assumes (Ba): what mass scaling scales for.
  double initial_modulus() const { return modulus(0.0); }
  /// The step after one whose elements reached `stats`, from the current step `dt` (s).
  double next(const ElementStats& stats, double dt) const {
    if (!adaptive_) return dt;
    const auto& eps = stats.eps_eq;
    if (eps.empty()) return std::min(limit(0.0), 1.01 * dt);
    const auto& table = *model_.material().table;
    double best = std::numeric_limits<double>::infinity();
    const int n = static_cast<int>(eps.size());
    if (c_ == 0) {
      double rate = 0;
#pragma omp parallel for schedule(static) reduction(max : rate)
      for (int e = 0; e < n; ++e)
        rate = std::max(rate, model_.element_rate(e, table.max_modulus_up_to(1.2 * eps[e] + 0.02)));
      best = 2.0 / rate;
    } else {
#pragma omp parallel for schedule(static) reduction(min : best)
      for (int e = 0; e < n; ++e)
        best = std::min(
            best, model_.element_time_step(e, c_, table.max_modulus_up_to(1.2 * eps[e] + 0.02)));
    }
    return std::min(safety_ * std::min(effects_limit_, best), 1.01 * dt);
  }

 private:
  double limit(double eps_max) const {
    return safety_ * std::min(effects_limit_, model_.stable_time_step(c_, modulus(eps_max)));
  }
  double modulus(double eps_max) const {
    return adaptive_ ? model_.material().table->max_modulus_up_to(1.2 * eps_max + 0.02)
                     : model_.material().max_shear_modulus();
  }
  const SolidModel& model_;
  double effects_limit_, safety_, c_;
  bool adaptive_;
};

}  // namespace urosim::solid
