#include "common/log.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <utility>

namespace urosim {
namespace {

/// The one piece of process-wide state: every line of the process carries the same prefix, and
/// threads (the solid's OpenMP loops) must not interleave half lines.
struct LogState {
  std::mutex mutex;
  std::string prefix;
};

LogState& log_state() {
  static LogState state;
  return state;
}

bool stderr_is_terminal() {
  return ::isatty(::fileno(stderr)) == 1;
}

// The whole line goes out in one write, so that ranks sharing a terminal do not mix characters.
void write_stderr(const std::string& text) {
  std::fwrite(text.data(), 1, text.size(), stderr);
  std::fflush(stderr);
}

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  char buf[48];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%d min %02d s", static_cast<int>(s / 60),
                  static_cast<int>(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%d h %02d min", static_cast<int>(s / 3600),
                  static_cast<int>(s / 60) % 60);
  return buf;
}

}  // namespace

void set_log_prefix(const std::string& prefix) {
  LogState& st = log_state();
  std::lock_guard lock(st.mutex);
  st.prefix = prefix;
}

void log_line(const std::string& text) {
  LogState& st = log_state();
  std::lock_guard lock(st.mutex);
  // On a terminal a progress line may sit unterminated on the last row: clear it first, the
  // next progress update redraws it below.
  const char* clear = stderr_is_terminal() ? "\r\033[K" : "";
  write_stderr(clear + st.prefix + text + "\n");
}

double wall_now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

double Timers::total(const std::string& name) const {
  const auto it = totals_.find(name);
  return it == totals_.end() ? 0.0 : it->second;
}

Progress::Progress(double t_end, std::string label)
    : t_end_(t_end),
      t_start_wall_(wall_now()),
      label_(std::move(label)),
      tty_(stderr_is_terminal()) {}

namespace {

std::string progress_text(const std::string& label, double t, double t_end, long steps,
                          double elapsed, bool done) {
  const double fraction = t_end > 0 ? std::clamp(t / t_end, 0.0, 1.0) : 1.0;
  std::string s = label.empty() ? "" : label + ": ";
  s += "t = " + format_number(t) + " s / " + format_number(t_end) + " s (" +
       std::to_string(static_cast<int>(std::floor(100 * fraction))) + "%)";
  if (elapsed > 0) s += ", " + format_number(static_cast<double>(steps) / elapsed) + " steps/s";
  if (done) {
    s += ", wall " + format_duration(elapsed);
  } else if (fraction > 0) {
    s += ", ETA " + format_duration(elapsed * (1 - fraction) / fraction);
  }
  return s;
}

}  // namespace

void Progress::update(double t, long steps) {
  const double now = wall_now();
  if (tty_) {
    // Redrawing faster than the eye reads costs time in a tight step loop.
    if (now - last_print_ < 0.2) return;
    last_print_ = now;
    LogState& st = log_state();
    std::lock_guard lock(st.mutex);
    write_stderr("\r" + st.prefix +
                 progress_text(label_, t, t_end_, steps, now - t_start_wall_, false) + "\033[K");
    return;
  }
  // A log file gets one line per 10% crossed; 100% is left to finish(), which says it is done.
  const double fraction = t_end_ > 0 ? t / t_end_ : 1.0;
  const int decile = std::clamp(static_cast<int>(std::floor(10 * fraction + 1e-9)), 0, 9);
  if (decile <= std::max(last_decile_, 0)) return;
  last_decile_ = decile;
  last_print_ = now;
  log_line(progress_text(label_, t, t_end_, steps, now - t_start_wall_, false));
}

void Progress::finish(double t, long steps) {
  const double now = wall_now();
  last_decile_ = 10;
  last_print_ = now;
  const std::string text = progress_text(label_, t, t_end_, steps, now - t_start_wall_, true);
  if (tty_) {
    LogState& st = log_state();
    std::lock_guard lock(st.mutex);
    write_stderr("\r" + st.prefix + text + "\033[K\n");
  } else {
    log_line(text);
  }
}

}  // namespace urosim
