// The window's force history: exact for forces linear in time, and the impulse the solid's
// substeps deliver equals the stated history's (issue 6, tests 2 and 3).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "coupler/force_history.hpp"

namespace urosim::coupler {
namespace {

// A force linear in time, three components of two points: F_i(t) = a_i + b_i t (dyn).
std::vector<double> linear(double t) {
  const double a[6] = {1.0, -2.0, 0.5, 3.0, 0.0, -1.25};
  const double b[6] = {40.0, 10.0, -25.0, 0.0, 7.5, 100.0};
  std::vector<double> f(6);
  for (int i = 0; i < 6; ++i)
    f[i] = a[i] + b[i] * t;
  return f;
}

constexpr double kDt = 1e-2;  // the window (s)

double largest_difference(const std::vector<double>& x, const std::vector<double>& y) {
  double d = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    d = std::max(d, std::abs(x[i] - y[i]));
  return d;
}

TEST(ForceHistory, ExtrapolationIsExactForALinearForce) {
  ForceHistory h(1);
  h.begin_window(linear(0));
  std::vector<double> f;
  h.at(0.5, f);
  EXPECT_EQ(f, linear(0));  // the first window holds: no F_n-1 yet
  h.begin_window(linear(kDt));
  for (const double s : {0.0, 0.05, 0.5, 0.95, 1.0}) {
    h.at(s, f);
    EXPECT_LT(largest_difference(f, linear(kDt + s * kDt)), 1e-13) << "s " << s;
  }
}

TEST(ForceHistory, InterpolationIsExactForALinearForceAndHoldingHoldsIt) {
  ForceHistory implicit(0), hold(0);
  for (ForceHistory* h : {&implicit, &hold}) {
    h->begin_window(linear(0));
    h->begin_window(linear(kDt));
  }
  implicit.set_estimate(linear(2 * kDt));
  std::vector<double> f;
  for (const double s : {0.0, 0.1, 0.5, 1.0}) {
    implicit.at(s, f);
    EXPECT_LT(largest_difference(f, linear(kDt + s * kDt)), 1e-13) << "s " << s;
    hold.at(s, f);
    EXPECT_EQ(f, linear(kDt));
  }
}

// The solid's central difference kicks with F(t_k) at t_k = t_n + k dt / N; the sum of the N
// kicks is the stated history's impulse over [-1/2N, 1 - 1/2N] of the window, to round-off, for
// the explicit (extrapolated) and the implicit (interpolated) histories, N = 1, 10, 6400.
TEST(ForceHistory, SubstepImpulsesSumToTheStatedHistorysImpulse) {
  for (const long n : {1L, 10L, 6400L}) {
    ForceHistory extrapolated(1), interpolated(0);
    for (ForceHistory* h : {&extrapolated, &interpolated}) {
      h->begin_window(linear(0));
      h->begin_window(linear(kDt));
    }
    interpolated.set_estimate(linear(2 * kDt) /* any estimate */);
    for (const ForceHistory* h : {&extrapolated, &interpolated}) {
      std::vector<double> kicks(h->size(), 0.0), f, stated;
      const double dt = kDt / static_cast<double>(n);
      for (long k = 0; k < n; ++k) {
        h->at(static_cast<double>(k) / static_cast<double>(n), f);
        for (std::size_t i = 0; i < f.size(); ++i)
          kicks[i] += f[i] * dt;
      }
      const double s0 = ForceHistory::kicked_from(n);
      h->impulse(s0, 1 + s0, kDt, stated);
      for (std::size_t i = 0; i < f.size(); ++i)
        EXPECT_NEAR(kicks[i], stated[i], 1e-10 * std::abs(stated[i]) + 1e-15)
            << "N " << n << ", value " << i;
    }
  }
}

// The impulse of the whole window is the trapezoid of its ends (the history is linear).
TEST(ForceHistory, TheWindowsImpulseIsTheMeanOfItsEndsTimesTheStep) {
  ForceHistory h(0);
  h.begin_window(linear(0));
  h.set_estimate(linear(kDt));
  std::vector<double> j;
  h.impulse(0, 1, kDt, j);
  const std::vector<double> a = linear(0), b = linear(kDt);
  for (std::size_t i = 0; i < j.size(); ++i)
    EXPECT_NEAR(j[i], 0.5 * (a[i] + b[i]) * kDt, 1e-16);
}

}  // namespace
}  // namespace urosim::coupler
