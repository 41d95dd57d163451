#include "coupler/aitken_relaxation.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace urosim::coupler {

AitkenRelaxation::AitkenRelaxation(double initial) : initial_(initial), factor_(initial) {
  UROSIM_CHECK(initial > 0 && initial <= 1, "coupling.relaxation: ", initial,
               "; accepted: 0 < relaxation <= 1");
}

void AitkenRelaxation::begin_window() {
  factor_ = initial_;
  last_residual_.clear();
}

double AitkenRelaxation::relax(std::vector<double>& x, const std::vector<double>& g) {
  UROSIM_CHECK(g.size() == x.size(), "coupler: ", g.size(), " values of G for ", x.size(),
               " unknown values");
  std::vector<double> r(x.size());
  double largest = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    r[i] = g[i] - x[i];
    largest = std::max(largest, std::abs(r[i]));
  }
  if (!last_residual_.empty()) {
    double num = 0, den = 0;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const double d = r[i] - last_residual_[i];
      num += last_residual_[i] * d;
      den += d * d;
    }
    // Equal residuals leave no secant: keep the factor.
    if (den > 0) factor_ = -factor_ * num / den;
  }
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] += factor_ * r[i];
  last_residual_ = std::move(r);
  return largest;
}

}  // namespace urosim::coupler
