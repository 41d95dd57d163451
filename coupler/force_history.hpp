#pragma once
/// The force on the IB points over one window t_n -> t_n+1, as the scheme states it (issue 6):
/// the explicit scheme holds F_n (degree 0) or extrapolates F_n-1, F_n linearly (degree 1); the
/// implicit one interpolates linearly between F_n and the current estimate of F_n+1. Each is
/// F(s) = a + b s in the window's fraction s = (t - t_n) / dt, so the solid samples it at its
/// substeps and the impulse of the stated history is exact. Flat values, 3 per point (dyn).
#include <vector>

namespace urosim::coupler {

class ForceHistory {
 public:
  /// `extrapolation`: 0 or 1 (the explicit scheme's degree; the implicit scheme's estimate
  /// replaces it once set_estimate() is called in a window).
  explicit ForceHistory(int extrapolation);

  /// A window starts with the force the fluid returned at its start; the last one becomes F_n-1.
  /// The first window, with no F_n-1, holds F_n.
  void begin_window(std::vector<double> f_start);
  /// The implicit scheme's current estimate of F_n+1: the history interpolates to it.
  void set_estimate(const std::vector<double>& f_end);

  /// F at the window fraction s, into out (resized).
  void at(double s, std::vector<double>& out) const;
  /// The integral of F from fraction s0 to s1 of a window of dt seconds, into out (dyn s).
  void impulse(double s0, double s1, double dt, std::vector<double>& out) const;
  /// The solid's central difference kicks at its N substeps' starts, t_n + k dt / N, each over
  /// a step centred there: together the fractions [-1 / 2N, 1 - 1 / 2N], whose stated impulse
  /// they deliver exactly for a linear history.
  static double kicked_from(long substeps) { return -0.5 / static_cast<double>(substeps); }

  std::size_t size() const { return start_.size(); }

 private:
  int extrapolation_;
  std::vector<double> start_, slope_;  // a = F_n, b
};

}  // namespace urosim::coupler
