// Unit suffixes and their CGS factors. The table is the single source of truth: the accepted
// lists in messages, the wrong-dimension hints and the conversions all come from it.
#include "common/units.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <system_error>

#include "common/error.hpp"

namespace urosim {
namespace {

struct Unit {
  Dim dim;
  std::string_view suffix;
  double to_cgs;
};

// Order within a dimension is the order shown to the user: CGS first, then the common ones.
constexpr std::array kUnits{
    Unit{Dim::length, "cm", 1.0},
    Unit{Dim::length, "mm", 0.1},
    Unit{Dim::length, "m", 100.0},
    Unit{Dim::length, "um", 1e-4},
    Unit{Dim::area, "cm2", 1.0},
    Unit{Dim::area, "mm2", 1e-2},
    Unit{Dim::area, "m2", 1e4},
    Unit{Dim::time, "s", 1.0},
    Unit{Dim::time, "ms", 1e-3},
    Unit{Dim::time, "us", 1e-6},
    Unit{Dim::time, "min", 60.0},
    Unit{Dim::mass, "g", 1.0},
    Unit{Dim::mass, "kg", 1e3},
    Unit{Dim::mass, "mg", 1e-3},
    Unit{Dim::force, "dyn", 1.0},
    Unit{Dim::force, "N", 1e5},
    Unit{Dim::force, "mN", 1e2},
    Unit{Dim::pressure, "Ba", 1.0},
    Unit{Dim::pressure, "Pa", 10.0},
    Unit{Dim::pressure, "kPa", 1e4},
    Unit{Dim::pressure, "MPa", 1e7},
    Unit{Dim::pressure, "mmHg", 133.322387415 * 10.0},  // conventional mmHg, in Pa
    Unit{Dim::pressure, "cmH2O", 98.0665 * 10.0},       // conventional cmH2O, in Pa
    Unit{Dim::pressure, "dyn/cm2", 1.0},
    Unit{Dim::density, "g/cm3", 1.0},
    Unit{Dim::density, "kg/m3", 1e-3},
    Unit{Dim::viscosity, "P", 1.0},
    Unit{Dim::viscosity, "cP", 1e-2},
    Unit{Dim::viscosity, "Pa.s", 10.0},
    Unit{Dim::velocity, "cm/s", 1.0},
    Unit{Dim::velocity, "mm/s", 0.1},
    Unit{Dim::velocity, "m/s", 100.0},
    Unit{Dim::acceleration, "cm/s2", 1.0},
    Unit{Dim::acceleration, "m/s2", 100.0},
    Unit{Dim::stiffness, "dyn/cm", 1.0},
    Unit{Dim::stiffness, "N/m", 1e3},
    Unit{Dim::frequency, "1/s", 1.0},
    Unit{Dim::frequency, "Hz", 1.0},
};

// "a length", "an area": messages read as sentences.
std::string with_article(Dim dim) {
  if (dim == Dim::none) return "a dimensionless number";
  const std::string_view name = dim_name(dim);
  const bool vowel = name.find_first_of("aeiou") == 0;
  return cat(vowel ? "an " : "a ", name);
}

std::string accepted_clause(Dim dim) {
  if (dim == Dim::none) return "accepted: a bare number (no unit)";
  return cat("accepted: ", accepted_units(dim));
}

// The first listed unit of a dimension is its CGS unit (used in examples).
std::string_view cgs_unit(Dim dim) {
  for (const Unit& u : kUnits) {
    if (u.dim == dim) return u.suffix;
  }
  return {};
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

}  // namespace

std::string_view dim_name(Dim dim) {
  switch (dim) {
    case Dim::none:
      return "dimensionless";
    case Dim::length:
      return "length";
    case Dim::area:
      return "area";
    case Dim::time:
      return "time";
    case Dim::mass:
      return "mass";
    case Dim::force:
      return "force";
    case Dim::pressure:
      return "pressure";
    case Dim::density:
      return "density";
    case Dim::viscosity:
      return "viscosity";
    case Dim::velocity:
      return "velocity";
    case Dim::acceleration:
      return "acceleration";
    case Dim::stiffness:
      return "stiffness";
    case Dim::frequency:
      return "frequency";
  }
  return "unknown";
}

std::string accepted_units(Dim dim) {
  std::string out;
  for (const Unit& u : kUnits) {
    if (u.dim != dim) continue;
    if (!out.empty()) out += ", ";
    out += u.suffix;
  }
  return out;
}

double parse_quantity(std::string_view text, Dim dim, std::string_view key) {
  const std::string_view s = trim(text);
  const auto fail = [&](const std::string& what) {
    return InputError(cat(key, ": '", text, "' — ", what, "; ", accepted_clause(dim)));
  };
  if (s.empty()) throw fail(cat("empty; expected ", with_article(dim)));

  // from_chars rejects a leading '+', which people write ("+5 mm") and YAML allows.
  const std::size_t skip = s.front() == '+' ? 1 : 0;
  double value = 0.0;
  const char* begin = s.data() + skip;
  const char* end = s.data() + s.size();
  const auto [stop, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || stop == begin) {
    const std::string example = dim == Dim::none ? "" : cat(" such as '1 ", cgs_unit(dim), "'");
    throw fail(cat("not a number; expected ", with_article(dim), example));
  }
  if (!std::isfinite(value)) throw fail("not a finite number");

  const std::string_view suffix =
      trim(std::string_view(stop, static_cast<std::size_t>(end - stop)));
  if (suffix.empty()) return value;  // a bare number is already CGS

  for (const Unit& u : kUnits) {
    if (u.suffix != suffix) continue;
    if (u.dim == dim) return value * u.to_cgs;
    throw fail(cat("'", suffix, "' is ", with_article(u.dim), ", expected ", with_article(dim)));
  }
  throw fail(cat("unknown unit '", suffix, "'"));
}

}  // namespace urosim
