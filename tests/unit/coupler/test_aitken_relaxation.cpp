// Aitken's relaxation of the implicit window: the secant of two residuals solves a scalar linear
// fixed point in two relaxed steps, converges where the plain iteration diverges (the added-mass
// case: G's factor below -1), and repeats bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/error.hpp"
#include "coupler/aitken_relaxation.hpp"

namespace urosim::coupler {
namespace {

// G(x) = c + L x, L diagonal: a light wall's positions overshoot (L_ii < -1).
std::vector<double> g_of(const std::vector<double>& x, const std::vector<double>& l) {
  std::vector<double> g(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    g[i] = 1.0 + l[i] * x[i];
  return g;
}

TEST(AitkenRelaxation, ASecantSolvesAScalarLinearFixedPointInTwoSteps) {
  const std::vector<double> l{-3.0};  // x = 1 - 3x: x* = 0.25; unrelaxed it diverges 3x a step
  std::vector<double> x{0.0};
  AitkenRelaxation a(0.5);
  a.relax(x, g_of(x, l));  // w 0.5: x = 0.5
  a.relax(x, g_of(x, l));  // the secant's factor 1/4: x* at once
  EXPECT_NEAR(x[0], 0.25, 1e-15);
  EXPECT_NEAR(a.factor(), 0.25, 1e-15);
  EXPECT_LT(a.relax(x, g_of(x, l)), 1e-14);
}

TEST(AitkenRelaxation, ConvergesWhereThePlainIterationDiverges) {
  const std::vector<double> l{-1.8, -1.2, -0.5, 0.3};
  std::vector<double> plain(4, 0.0), x(4, 0.0);
  for (int k = 0; k < 30; ++k)
    plain = g_of(plain, l);
  EXPECT_GT(std::abs(plain[0]), 1e6);
  AitkenRelaxation a(0.5);
  int k = 0;
  while (a.relax(x, g_of(x, l)) > 1e-12 && k < 100)
    ++k;
  EXPECT_LT(k, 60);
  for (std::size_t i = 0; i < x.size(); ++i)
    EXPECT_NEAR(x[i], 1.0 / (1.0 - l[i]), 1e-11);
}

TEST(AitkenRelaxation, RepeatedInputsRepeatBitForBitAndEachWindowStartsAgain) {
  const std::vector<double> l{-1.8, -1.2, -0.5, 0.3};
  std::vector<double> first, second;
  AitkenRelaxation a(0.5);
  for (std::vector<double>* out : {&first, &second}) {
    a.begin_window();
    std::vector<double> x(4, 0.0);
    for (int k = 0; k < 12; ++k)
      a.relax(x, g_of(x, l));
    *out = x;
  }
  EXPECT_EQ(first, second);
  EXPECT_THROW(AitkenRelaxation(0.0), InputError);
  EXPECT_THROW(AitkenRelaxation(1.5), InputError);
}

}  // namespace
}  // namespace urosim::coupler
