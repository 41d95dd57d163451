#pragma once
/// Errors in two tiers (STYLE rule 9): UROSIM_CHECK is always on and says what is wrong and what
/// to change; UROSIM_ASSERT is for programming errors and vanishes in Release builds.
#include <cassert>
#include <sstream>
#include <stdexcept>
#include <string>

namespace urosim {

/// Bad input: a scene key, a unit, a file, a mesh, a time step. Executables exit with status 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A run that started correctly and then failed (blow-up, a partner that died). Exit status 3.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Concatenates anything streamable: cat("dt ", dt, " s above the limit ", limit).
template <typename... Args>
std::string cat(const Args&... args) {
  std::ostringstream s;
  s.precision(6);
  (s << ... << args);
  return s.str();
}

}  // namespace urosim

/// Always-on check of input; throws urosim::InputError with the concatenated message.
#define UROSIM_CHECK(cond, ...)                                          \
  do {                                                                   \
    if (!(cond)) throw ::urosim::InputError(::urosim::cat(__VA_ARGS__)); \
  } while (0)

/// Debug-only check of an internal invariant.
#define UROSIM_ASSERT(cond) assert(cond)
