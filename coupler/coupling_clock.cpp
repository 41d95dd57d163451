#include "coupler/coupling_clock.hpp"

#include <cmath>

#include "common/error.hpp"

namespace urosim::coupler {

namespace {
// A ratio within this of a whole number is that number: 1e-4 / 1e-5 is 10, not 11.
constexpr double kSlack = 1e-9;
}  // namespace

CouplingClock::CouplingClock(double fluid_dt, double solid_limit, std::optional<long> substeps)
    : fluid_dt_(fluid_dt), n_(0) {
  UROSIM_CHECK(fluid_dt > 0 && std::isfinite(fluid_dt), "time.fluid_dt: ", fluid_dt,
               " s; a coupled run needs a fixed step > 0");
  UROSIM_CHECK(solid_limit > 0, "coupling: the solid's stable step ", solid_limit,
               " s must be > 0");
  const double ratio = fluid_dt / solid_limit;
  if (!substeps) {
    const double whole = std::ceil(ratio * (1 - kSlack));
    UROSIM_CHECK(whole < 1e12, "coupling.substeps: auto gives ", whole,
                 " solid steps a fluid step (time.fluid_dt ", fluid_dt, " s, the solid's limit ",
                 solid_limit, " s); lower time.fluid_dt");
    n_ = std::max(1L, static_cast<long>(whole));
  } else {
    n_ = *substeps;
    UROSIM_CHECK(n_ >= 1, "coupling.substeps: ", n_, "; accepted: a whole number >= 1 or auto");
    UROSIM_CHECK(ratio <= static_cast<double>(n_) * (1 + kSlack), "coupling.substeps: ", n_,
                 " gives a solid step of ", fluid_dt / static_cast<double>(n_),
                 " s, above the solid's stable limit ", solid_limit, " s; at least ",
                 static_cast<long>(std::ceil(ratio * (1 - kSlack))), " or auto");
  }
}

}  // namespace urosim::coupler
