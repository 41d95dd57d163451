#include "coupler/force_history.hpp"

#include "common/error.hpp"

namespace urosim::coupler {

ForceHistory::ForceHistory(int extrapolation) : extrapolation_(extrapolation) {
  UROSIM_CHECK(extrapolation == 0 || extrapolation == 1, "coupling.extrapolation: ", extrapolation,
               "; accepted: 0, 1");
}

void ForceHistory::begin_window(std::vector<double> f_start) {
  const bool first = start_.empty();
  UROSIM_CHECK(first || f_start.size() == start_.size(), "coupler: ", f_start.size(),
               " force values for a history of ", start_.size());
  const std::vector<double> last = first ? f_start : std::move(start_);
  start_ = std::move(f_start);
  slope_.assign(start_.size(), 0.0);
  if (extrapolation_ == 1)
    for (std::size_t i = 0; i < start_.size(); ++i)
      slope_[i] = start_[i] - last[i];
}

void ForceHistory::set_estimate(const std::vector<double>& f_end) {
  UROSIM_CHECK(f_end.size() == start_.size(), "coupler: ", f_end.size(),
               " force values for a history of ", start_.size());
  for (std::size_t i = 0; i < start_.size(); ++i)
    slope_[i] = f_end[i] - start_[i];
}

void ForceHistory::at(double s, std::vector<double>& out) const {
  out.resize(start_.size());
  for (std::size_t i = 0; i < start_.size(); ++i)
    out[i] = start_[i] + s * slope_[i];
}

void ForceHistory::impulse(double s0, double s1, double dt, std::vector<double>& out) const {
  out.resize(start_.size());
  const double length = (s1 - s0) * dt, mean_s = 0.5 * (s0 + s1);
  for (std::size_t i = 0; i < start_.size(); ++i)
    out[i] = length * (start_[i] + mean_s * slope_[i]);
}

}  // namespace urosim::coupler
