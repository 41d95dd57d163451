// The coupled clock: integer ticks, N substeps a window, auto N, and the solid's limit enforced.
#include <gtest/gtest.h>

#include <string>

#include "common/error.hpp"
#include "coupler/coupling_clock.hpp"

namespace urosim::coupler {
namespace {

TEST(CouplingClock, AutoTakesTheFewestSubstepsWithinTheSolidsLimit) {
  EXPECT_EQ(CouplingClock(1e-4, 1e-5, std::nullopt).substeps(), 10);  // 10.000..., not 11
  EXPECT_EQ(CouplingClock(1e-4, 1.1e-5, std::nullopt).substeps(), 10);
  EXPECT_EQ(CouplingClock(1e-4, 0.99e-5, std::nullopt).substeps(), 11);
  EXPECT_EQ(CouplingClock(1e-4, 1.0, std::nullopt).substeps(), 1);
  const CouplingClock c(1e-4, 1.5625e-8, std::nullopt);
  EXPECT_EQ(c.substeps(), 6400);
  EXPECT_LE(c.solid_dt(), 1.5625e-8 * (1 + 1e-9));
}

// 6400 substeps a window: the window's last tick ends on the fluid's time, window after window,
// and a loop over ticks takes exactly 6400 solid steps a window.
TEST(CouplingClock, SixThousandFourHundredSubstepsNeverDrift) {
  const double fluid_dt = 1e-4;
  const CouplingClock c(fluid_dt, fluid_dt / 6400, 6400);
  long steps = 0;
  for (long window = 0; window < 50; ++window) {
    for (long tick = window * c.substeps(); tick < (window + 1) * c.substeps(); ++tick)
      ++steps;
    EXPECT_EQ(c.time((window + 1) * c.substeps()), c.window_start(window + 1));
    EXPECT_EQ(c.window_start(window + 1), static_cast<double>(window + 1) * fluid_dt);
  }
  EXPECT_EQ(steps, 50 * 6400);
  // Summing the solid step drifts off the window's end (the reason for ticks).
  double summed = 0;
  for (long k = 0; k < 50 * 6400; ++k)
    summed += c.solid_dt();
  EXPECT_NE(summed, c.window_start(50));
  EXPECT_NEAR(c.time(6400 * 7 + 3200), 7.5 * fluid_dt, 1e-18);
}

TEST(CouplingClock, SubstepsAboveTheSolidsLimitAreRefusedWithTheLimit) {
  EXPECT_EQ(CouplingClock(1e-4, 1e-5, 10).substeps(), 10);
  try {
    CouplingClock(1e-4, 1e-5, 5);
    FAIL() << "5 substeps of 2e-5 s accepted above a 1e-5 s limit";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "coupling.substeps: 5 gives a solid step of 2e-05 s, above the solid's stable limit "
              "1e-05 s; at least 10 or auto");
  }
  EXPECT_THROW(CouplingClock(0, 1e-5, std::nullopt), InputError);
  EXPECT_THROW(CouplingClock(1e-4, 1e-5, 0), InputError);
}

}  // namespace
}  // namespace urosim::coupler
