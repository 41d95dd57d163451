// IQN-ILS for the implicit window: on a linear fixed point x = c + L x of n unknowns the least
// squares model is exact after n differences (the secant conditions span the space), so it
// converges in at most n + 1 relaxed steps where the plain iteration diverges; columns reused
// from a window with the same L solve the next window at once; inputs repeat bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "coupler/quasi_newton.hpp"

namespace urosim::coupler {
namespace {

std::vector<double> g_of(const std::vector<double>& x, const std::vector<double>& l, double c) {
  std::vector<double> g(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    g[i] = c + l[i] * x[i];
  return g;
}

// Steps until max |G(x) - x| < tol (the residual before the step that would follow).
int solve(QuasiNewton& q, std::vector<double>& x, const std::vector<double>& l, double c) {
  int k = 0;
  while (q.relax(x, g_of(x, l, c)) > 1e-12 && k < 100)
    ++k;
  return k;
}

TEST(QuasiNewton, ALinearFixedPointOfFourUnknownsInFiveSteps) {
  const std::vector<double> l{-20.0, -5.0, -1.2, 0.3};  // a strong added mass: plain diverges
  std::vector<double> x(4, 0.0);
  QuasiNewton q(0.5, 0);
  EXPECT_LE(solve(q, x, l, 1.0), 5);
  for (std::size_t i = 0; i < x.size(); ++i)
    EXPECT_NEAR(x[i], 1.0 / (1.0 - l[i]), 1e-12);
}

TEST(QuasiNewton, ReusedColumnsSolveTheNextWindowInOneStep) {
  const std::vector<double> l{-20.0, -5.0, -1.2, 0.3};
  QuasiNewton q(0.5, 1);
  std::vector<double> x(4, 0.0);
  solve(q, x, l, 1.0);
  q.begin_window();
  std::vector<double> y(4, 0.0);
  // The next window's G differs by its constant only: the model from the last holds.
  EXPECT_LE(solve(q, y, l, 2.0), 1);
  for (std::size_t i = 0; i < y.size(); ++i)
    EXPECT_NEAR(y[i], 2.0 / (1.0 - l[i]), 1e-10);
}

TEST(QuasiNewton, RepeatedInputsRepeatBitForBit) {
  const std::vector<double> l{-20.0, -5.0, -1.2, 0.3};
  std::vector<std::vector<double>> runs;
  for (int r = 0; r < 2; ++r) {
    QuasiNewton q(0.5, 2);
    std::vector<double> x(4, 0.0);
    for (int w = 0; w < 3; ++w) {
      q.begin_window();
      solve(q, x, l, 1.0 + w);
    }
    runs.push_back(x);
  }
  EXPECT_EQ(runs[0], runs[1]);
}

// A G that answers one input twice alike (a stalled fluid) gives the model a zero secant; it
// must not propose the same input again (it did, to the cap), but start afresh from a relaxed
// step.
TEST(QuasiNewton, APairSeenTwiceIsNotProposedAgain) {
  const std::vector<double> l{-20.0, -5.0, -1.2, 0.3};
  QuasiNewton q(0.5, 0);
  std::vector<double> x(4, 0.0);
  q.relax(x, g_of(x, l, 1.0));
  q.relax(x, g_of(x, l, 1.0));
  const std::vector<double> x2 = x, g2 = g_of(x, l, 1.0);
  std::vector<double> proposed = x2;
  q.relax(proposed, g2);  // the model's next input from (x2, g2)
  std::vector<double> again = x2;
  q.relax(again, g2);  // (x2, g2) once more
  ASSERT_EQ(q.columns(), 0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_NE(again[i], proposed[i]);
    EXPECT_DOUBLE_EQ(again[i], x2[i] + 0.5 * (g2[i] - x2[i]));
  }
}

}  // namespace
}  // namespace urosim::coupler
