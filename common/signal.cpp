// Savitzky-Golay smoothing and pulse metrics. The filter coefficients come from one small least
// squares per distinct evaluation position (Eigen QR), on coordinates scaled to [-1, 1] so the
// Vandermonde matrix stays well conditioned at high orders and long windows.
#include "common/signal.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>

namespace urosim {
namespace {

// The rows h(s) with (h(s) . y) = the least-squares polynomial over a window of w samples,
// evaluated at the scaled position s: P = pinv(A), h(s) = [1 s s^2 ...] P.
class SgFit {
 public:
  SgFit(int window, int order) : m_(window / 2) {
    const double scale = m_ > 0 ? 1.0 / m_ : 1.0;
    Eigen::MatrixXd a(window, order + 1);
    for (int j = 0; j < window; ++j) {
      const double s = (j - m_) * scale;
      double power = 1;
      for (int i = 0; i <= order; ++i) {
        a(j, i) = power;
        power *= s;
      }
    }
    pinv_ = a.colPivHouseholderQr().solve(Eigen::MatrixXd::Identity(window, window));
    scale_ = scale;
  }
  /// Weights for the sample `offset` positions from the window's centre.
  Eigen::RowVectorXd weights(int offset) const {
    const double s = offset * scale_;
    Eigen::RowVectorXd e(pinv_.rows());
    double power = 1;
    for (int i = 0; i < e.size(); ++i) {
      e(i) = power;
      power *= s;
    }
    return e * pinv_;
  }
  int half() const { return m_; }

 private:
  int m_;
  double scale_ = 1;
  Eigen::MatrixXd pinv_;
};

double apply(const Eigen::RowVectorXd& h, std::span<const double> y, std::size_t first) {
  double sum = 0;
  for (Eigen::Index j = 0; j < h.size(); ++j)
    sum += h(j) * y[first + static_cast<std::size_t>(j)];
  return sum;
}

// Linear interpolation of the time where p crosses `level` between samples j and j + 1.
double crossing(std::span<const double> t, std::span<const double> p, std::size_t j, double level) {
  const double dp = p[j + 1] - p[j];
  if (dp == 0) return 0.5 * (t[j] + t[j + 1]);
  return t[j] + (level - p[j]) / dp * (t[j + 1] - t[j]);
}

// The crossings of `level` on either side of the peak at index ip; clipped to the series' ends.
std::pair<double, double> width_at(std::span<const double> t, std::span<const double> p,
                                   std::size_t ip, double level, bool& complete) {
  std::size_t lo = ip;
  while (lo > 0 && p[lo - 1] > level)
    --lo;
  std::size_t hi = ip;
  while (hi + 1 < p.size() && p[hi + 1] > level)
    ++hi;
  complete = lo > 0 && hi + 1 < p.size();
  const double start = lo > 0 ? crossing(t, p, lo - 1, level) : t.front();
  const double end = hi + 1 < p.size() ? crossing(t, p, hi, level) : t.back();
  return {start, end};
}

}  // namespace

std::vector<double> savitzky_golay(std::span<const double> y, int window, int order) {
  if (window < 1 || window % 2 == 0)
    throw std::invalid_argument("savitzky_golay: window " + std::to_string(window) +
                                " must be odd and >= 1");
  if (order < 0 || order >= window)
    throw std::invalid_argument("savitzky_golay: order " + std::to_string(order) +
                                " must be in [0, window)");
  const std::size_t n = y.size();
  if (n == 0) return {};
  if (static_cast<std::size_t>(window) > n) {
    window = static_cast<int>(n % 2 == 1 ? n : n - 1);
    order = std::min(order, window - 1);
  }
  const SgFit fit(window, order);
  const int m = fit.half();
  std::vector<double> out(n);
  const Eigen::RowVectorXd centre = fit.weights(0);
  for (std::size_t i = m; i + m < n; ++i)
    out[i] = apply(centre, y, i - m);
  // The ends: the first and last full windows' polynomials, evaluated off-centre.
  const std::size_t last = n - static_cast<std::size_t>(window);
  for (int i = 0; i < m; ++i) {
    out[i] = apply(fit.weights(i - m), y, 0);
    out[n - 1 - i] = apply(fit.weights(m - i), y, last);
  }
  return out;
}

int savitzky_golay_samples(double window_s, double sample_interval_s, int order) {
  long w = sample_interval_s > 0 ? std::lround(window_s / sample_interval_s) : 1;
  w = std::max<long>(w, order + 1);
  if (w % 2 == 0) ++w;
  return static_cast<int>(w);
}

double median(std::span<const double> values) {
  if (values.empty()) return 0;
  std::vector<double> v(values.begin(), values.end());
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  if (v.size() % 2 == 1) return v[mid];
  const double upper = v[mid];
  const double lower = *std::max_element(v.begin(), v.begin() + mid);
  return 0.5 * (lower + upper);
}

PulseMetrics pulse_metrics(std::span<const double> t, std::span<const double> p,
                           std::optional<double> resting, double threshold_fraction) {
  PulseMetrics r;
  const std::size_t n = std::min(t.size(), p.size());
  if (n < 3) return r;
  t = t.first(n);
  p = p.first(n);
  const std::size_t ip = std::max_element(p.begin(), p.end()) - p.begin();
  r.peak = p[ip];
  r.peak_time = t[ip];
  if (resting) {
    r.resting = *resting;
  } else {
    const std::size_t tenth = std::max<std::size_t>(1, n / 10);
    r.resting = std::min(median(p.first(tenth)), median(p.last(tenth)));
  }
  r.amplitude = r.peak - r.resting;
  if (!(r.amplitude > 0)) return r;
  r.valid = true;
  r.threshold = r.resting + threshold_fraction * r.amplitude;
  bool half_complete = false;
  std::tie(r.pulse_start, r.pulse_end) = width_at(t, p, ip, r.threshold, r.complete);
  r.pulse_duration_s = r.pulse_end - r.pulse_start;
  const auto [h0, h1] = width_at(t, p, ip, r.resting + 0.5 * r.amplitude, half_complete);
  r.pulse_half_width_s = h1 - h0;
  return r;
}

}  // namespace urosim
