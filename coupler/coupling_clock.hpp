#pragma once
/// Coupled time in integer ticks of the solid step (ARCHITECTURE.md, protocol 2): a window, one
/// fluid step, is N ticks, and every time is made from integers, never summed, so that 10, 640
/// or 6400 substeps end each window on n * fluid_dt exactly, on both sides.
#include <optional>

namespace urosim::coupler {

class CouplingClock {
 public:
  /// `fluid_dt`: fixed for the run (s); `solid_limit`: the solid's stable step (s); `substeps`: N,
  /// or nullopt for auto, N = ceil(fluid_dt / solid_limit).
  /// @throws InputError when fluid_dt / N exceeds solid_limit (both quoted) or a step is not > 0.
  CouplingClock(double fluid_dt, double solid_limit, std::optional<long> substeps);

  long substeps() const { return n_; }
  double fluid_dt() const { return fluid_dt_; }
  double solid_dt() const { return fluid_dt_ / static_cast<double>(n_); }
  /// Tick k's time: its whole windows, then the ticks into the last.
  double time(long tick) const {
    return static_cast<double>(tick / n_) * fluid_dt_ + static_cast<double>(tick % n_) * solid_dt();
  }
  double window_start(long window) const { return static_cast<double>(window) * fluid_dt_; }

 private:
  double fluid_dt_;
  long n_;
};

}  // namespace urosim::coupler
