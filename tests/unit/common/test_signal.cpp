// Savitzky-Golay smoothing and pulse metrics (common/signal): exactness on polynomials, the
// known noise reduction of the filter, and the widths of pulses with analytic answers.
#include "common/signal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace urosim {
namespace {

std::vector<double> sampled(int n, double dt, double (*f)(double)) {
  std::vector<double> y(n);
  for (int i = 0; i < n; ++i)
    y[i] = f(i * dt);
  return y;
}

double cubic(double t) {
  return 1.0 + 2.0 * t - 0.5 * t * t + 0.1 * t * t * t;
}

// A polynomial of degree <= order is its own least-squares fit: reproduced at every sample,
// the ends included (they evaluate the first and last full windows' polynomials).
TEST(SavitzkyGolay, ReproducesPolynomialsUpToItsOrder) {
  const auto y = sampled(101, 0.1, cubic);
  for (int order : {3, 4, 5}) {
    const auto s = savitzky_golay(y, 21, order);
    ASSERT_EQ(s.size(), y.size());
    for (std::size_t i = 0; i < y.size(); ++i)
      EXPECT_NEAR(s[i], y[i], 1e-10 * std::max(1.0, std::abs(y[i]))) << "order " << order;
  }
  const auto line = sampled(50, 0.2, [](double t) { return 3.0 - 0.25 * t; });
  const auto s1 = savitzky_golay(line, 9, 1);
  for (std::size_t i = 0; i < line.size(); ++i)
    EXPECT_NEAR(s1[i], line[i], 1e-10);
  // A series shorter than the window: the window shrinks to the series, still exact.
  const auto short_series = sampled(6, 0.1, cubic);
  const auto s2 = savitzky_golay(short_series, 11, 3);
  for (std::size_t i = 0; i < short_series.size(); ++i)
    EXPECT_NEAR(s2[i], short_series[i], 1e-10);
}

TEST(SavitzkyGolay, RejectsBadWindows) {
  const std::vector<double> y(10, 1.0);
  EXPECT_THROW(savitzky_golay(y, 4, 1), std::invalid_argument);
  EXPECT_THROW(savitzky_golay(y, 5, 5), std::invalid_argument);
  EXPECT_TRUE(savitzky_golay(std::vector<double>{}, 5, 2).empty());
  EXPECT_EQ(savitzky_golay_samples(0.2, 1e-3, 3), 201);
  EXPECT_EQ(savitzky_golay_samples(0.2, 0.05, 3), 5);
  EXPECT_EQ(savitzky_golay_samples(0.01, 0.05, 3), 5);  // at least order + 1, odd
}

// White noise of unit variance: the filter's output variance is sum h_j^2 of its centre weights,
// 1/w for order 0 (the moving average) and 3 (3m^2 + 3m - 1) / ((2m - 1)(2m + 1)(2m + 3)) for
// orders 2 and 3 (w = 2m + 1). 20000 samples of a fixed seed: within 20% (statistical).
TEST(SavitzkyGolay, ReducesWhiteNoiseByTheKnownFactor) {
  std::mt19937 rng(12345);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> y(20000);
  for (auto& v : y)
    v = noise(rng);
  const int w = 11, m = 5;
  const auto variance = [&](const std::vector<double>& s) {
    double sum = 0, sum2 = 0;
    long count = 0;
    for (std::size_t i = m; i + m < s.size(); ++i, ++count) {
      sum += s[i];
      sum2 += s[i] * s[i];
    }
    const double mean = sum / count;
    return sum2 / count - mean * mean;
  };
  const double raw = variance(y);
  const double v0 = variance(savitzky_golay(y, w, 0)) / raw;
  EXPECT_NEAR(v0, 1.0 / w, 0.2 / w);
  const double expected2 =
      3.0 * (3 * m * m + 3 * m - 1) / ((2 * m - 1) * (2 * m + 1) * (2 * m + 3));
  const double v2 = variance(savitzky_golay(y, w, 2)) / raw;
  EXPECT_NEAR(v2, expected2, 0.2 * expected2);
  const double v3 = variance(savitzky_golay(y, w, 3)) / raw;
  EXPECT_NEAR(v3, expected2, 0.2 * expected2);
  std::printf(
      "noise variance ratio: order 0 %.4f (1/w = %.4f), order 2 %.4f, order 3 %.4f (%.4f)\n", v0,
      1.0 / w, v2, v3, expected2);
}

// A trapezoid: resting 2, rising over [1, 2] s to 12, flat to 3.5 s, falling to 2 at 5 s. With
// the 2% threshold: from 1 + 0.02 x 1 s to 5 - 0.02 x 1.5 s; half amplitude: 1.5 to 4.25 s.
// Linear interpolation is exact on straight segments.
TEST(PulseMetrics, TrapezoidWidths) {
  const double dt = 1e-3;
  std::vector<double> t, p;
  for (int i = 0; i <= 7000; ++i) {
    const double s = i * dt;
    double v = 2;
    if (s > 1 && s < 2) v = 2 + 10 * (s - 1);
    if (s >= 2 && s <= 3.5) v = 12;
    if (s > 3.5 && s < 5) v = 12 - 10 * (s - 3.5) / 1.5;
    t.push_back(s);
    p.push_back(v);
  }
  for (const std::optional<double> resting :
       {std::optional<double>(), std::optional<double>(2.0)}) {
    const PulseMetrics m = pulse_metrics(t, p, resting);
    ASSERT_TRUE(m.valid);
    EXPECT_TRUE(m.complete);
    EXPECT_NEAR(m.resting, 2.0, 1e-12);
    EXPECT_NEAR(m.peak, 12.0, 1e-12);
    EXPECT_NEAR(m.amplitude, 10.0, 1e-12);
    EXPECT_NEAR(m.peak_time, 2.0, dt);
    EXPECT_NEAR(m.pulse_start, 1.02, 1e-9);
    EXPECT_NEAR(m.pulse_end, 4.97, 1e-9);
    EXPECT_NEAR(m.pulse_duration_s, 3.95, 1e-3 * 3.95);
    EXPECT_NEAR(m.pulse_half_width_s, 2.75, 1e-3 * 2.75);
  }
}

// A Gaussian of standard deviation sigma above resting 1: the width at a fraction f of the
// amplitude is 2 sigma sqrt(2 ln(1/f)) (FWHM at f = 1/2).
TEST(PulseMetrics, GaussianWidths) {
  const double sigma = 0.3, centre = 3.0, dt = 1e-3;
  std::vector<double> t, p;
  for (int i = 0; i <= 6000; ++i) {
    t.push_back(i * dt);
    p.push_back(1.0 + 20.0 * std::exp(-0.5 * std::pow((i * dt - centre) / sigma, 2)));
  }
  const PulseMetrics m = pulse_metrics(t, p);
  ASSERT_TRUE(m.valid);
  EXPECT_TRUE(m.complete);
  EXPECT_NEAR(m.resting, 1.0, 1e-9);
  EXPECT_NEAR(m.amplitude, 20.0, 1e-9);
  EXPECT_NEAR(m.peak_time, centre, 1e-9);
  const double full = 2 * sigma * std::sqrt(2 * std::log(50.0));
  const double half = 2 * sigma * std::sqrt(2 * std::log(2.0));
  EXPECT_NEAR(m.pulse_duration_s, full, 1e-3 * full);
  EXPECT_NEAR(m.pulse_half_width_s, half, 1e-3 * half);
}

// A pulse the series cuts off: the crossing is clipped to the end, and the estimated resting
// level is the one the series started from (the smaller of the two end medians).
TEST(PulseMetrics, PulseCutByTheEndOfTheSeries) {
  std::vector<double> t, p;
  for (int i = 0; i <= 1000; ++i) {
    const double s = i * 1e-2;
    t.push_back(s);
    p.push_back(s < 5 ? 0.0 : 10.0 * std::min(1.0, s - 5));
  }
  const PulseMetrics m = pulse_metrics(t, p);
  ASSERT_TRUE(m.valid);
  EXPECT_FALSE(m.complete);
  EXPECT_NEAR(m.resting, 0.0, 1e-12);
  EXPECT_NEAR(m.pulse_end, 10.0, 1e-12);
  EXPECT_NEAR(m.pulse_start, 5.02, 1e-9);
  EXPECT_FALSE(pulse_metrics(t, std::vector<double>(t.size(), 3.0)).valid);
}

TEST(Median, OddEvenAndEmpty) {
  EXPECT_EQ(median(std::vector<double>{3, 1, 2}), 2);
  EXPECT_EQ(median(std::vector<double>{4, 1, 3, 2}), 2.5);
  EXPECT_EQ(median(std::vector<double>{}), 0);
}

}  // namespace
}  // namespace urosim
