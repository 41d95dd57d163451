#pragma once
/// Interface quasi-Newton with an inverse Jacobian from a least-squares model (IQN-ILS, Degroote,
/// Bruggeman, Haelterman & Vierendeels 2009) for the implicit window's fixed point x = G(x), x
/// the IB points' positions at t_n+1. From the pairs seen so far, the differences of the
/// residuals r = G(x) - x (columns of V) and of the outputs G(x) (columns of W), the next input
/// is
///   x_k+1 = G(x_k) + W c,   c = argmin |V c + r_k|   (a small dense least squares: Eigen QR),
/// the secant model of every mode a strong added mass excites, where Aitken has one factor for
/// all (tests/coupled/small_tube.yaml to 1e-3: 5-7 fluid steps a window, Aitken 6-13). Columns
/// of the last `reuse` windows can stay in the model (none by default: on the coupled tube the
/// old windows' columns, carrying the fluid's solver noise of about 1e-3, made later windows
/// stall); columns the QR finds nearly dependent on newer ones are dropped. The first step of a
/// window without columns relaxes by the constant factor, and so does a step after the pair
/// seen last (a G that answered the same input alike), with the model started afresh.
#include <deque>
#include <vector>

namespace urosim::coupler {

class QuasiNewton {
 public:
  /// `initial`: the constant factor of a step without a model; `reuse`: windows whose columns
  /// stay; `filter`: a column goes when its QR diagonal falls below filter x the largest.
  QuasiNewton(double initial, int reuse, double filter = 1e-10);
  /// A new window: this window's columns join the reused ones; the oldest window goes.
  void begin_window();
  /// x <- the next input, from g = G(x); returns max |g - x|.
  double relax(std::vector<double>& x, const std::vector<double>& g);
  int columns() const;  ///< in the model now

 private:
  double initial_, filter_;
  int reuse_;
  // Columns, newest first: this window's, then the reused windows', each a (dr, dg) pair.
  struct Window {
    std::deque<std::vector<double>> dr, dg;
  };
  std::deque<Window> windows_;  // front: this window
  void erase_column(int k);     // k counted newest first over all windows
  std::vector<double> last_r_, last_g_;
};

}  // namespace urosim::coupler
