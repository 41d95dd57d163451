#pragma once
/// Logging (rank-prefixed when the process is one of several), wall-clock timers, and a progress
/// line for long runs.
#include <chrono>
#include <map>
#include <string>

#include "common/error.hpp"

namespace urosim {

/// Sets the prefix ("[solid] ", "[fluid 3] ") every log line of this process carries.
void set_log_prefix(const std::string& prefix);
/// A line to stderr with the prefix.
void log_line(const std::string& text);
template <typename... Args>
void log_info(const Args&... args) {
  log_line(cat(args...));
}

/// Seconds since an arbitrary epoch (steady clock).
double wall_now();

/// Named accumulating timers: the summary's `effects` shares and the bench's breakdowns.
class Timers {
 public:
  void add(const std::string& name, double seconds) { totals_[name] += seconds; }
  double total(const std::string& name) const;
  const std::map<std::string, double>& all() const { return totals_; }

 private:
  std::map<std::string, double> totals_;
};

/// Adds the scope's wall time to one timer.
class ScopedTimer {
 public:
  ScopedTimer(Timers& timers, const std::string& name)
      : timers_(timers), name_(name), t0_(wall_now()) {}
  ~ScopedTimer() { timers_.add(name_, wall_now() - t0_); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  Timers& timers_;
  std::string name_;
  double t0_;
};

/// "t = 0.12 s / 1 s (12%), 5400 steps/s, ETA 3 s": in place on a terminal, every 10% in a log.
class Progress {
 public:
  Progress(double t_end, std::string label);
  void update(double t, long steps);
  void finish(double t, long steps);

 private:
  double t_end_, t_start_wall_;
  std::string label_;
  bool tty_;
  int last_decile_ = -1;
  double last_print_ = 0;
};

}  // namespace urosim
