#pragma once
/// Aitken's dynamic relaxation of the implicit window's fixed point x = G(x), x the IB points'
/// positions at t_n+1 (Küttler & Wall 2008): x_k+1 = x_k + w_k r_k, r_k = G(x_k) - x_k,
///   w_k = -w_k-1 (r_k-1 . (r_k - r_k-1)) / |r_k - r_k-1|^2,
/// the secant of the last two residuals: exact in two steps for a scalar linear G, and it damps
/// the added-mass instability a light wall gives an unrelaxed iteration.
#include <vector>

namespace urosim::coupler {

class AitkenRelaxation {
 public:
  /// `initial`: the first factor of each window, 0 < initial <= 1.
  explicit AitkenRelaxation(double initial);

  /// Each window starts again from the initial factor.
  void begin_window();
  /// x <- x + w r, r = g - x, and the factor updated; returns max |r|.
  double relax(std::vector<double>& x, const std::vector<double>& g);
  double factor() const { return factor_; }

 private:
  double initial_, factor_;
  std::vector<double> last_residual_;
};

}  // namespace urosim::coupler
