#pragma once
/// Physical quantities with units, converted to CGS (cm, g, s, dyn, Ba, P) at parse time.
#include <string>
#include <string_view>

namespace urosim {

/// The dimension a scene value must have; each accepts a fixed list of unit suffixes.
enum class Dim {
  none,          ///< dimensionless (no suffix, or "%" not accepted)
  length,        ///< cm, mm, m, um
  area,          ///< cm2, mm2, m2
  time,          ///< s, ms, us, min
  mass,          ///< g, kg, mg
  force,         ///< dyn, N, mN
  pressure,      ///< Ba, Pa, kPa, mmHg, cmH2O, dyn/cm2
  density,       ///< g/cm3, kg/m3
  viscosity,     ///< P, cP, Pa.s
  velocity,      ///< cm/s, mm/s, m/s
  acceleration,  ///< cm/s2, m/s2
  stiffness,     ///< force per length: dyn/cm, N/m
  frequency,     ///< 1/s, Hz
};

/// Human name of a dimension ("pressure").
std::string_view dim_name(Dim dim);

/// The accepted unit suffixes of a dimension, comma separated ("Ba, Pa, kPa, mmHg, cmH2O,
/// dyn/cm2").
std::string accepted_units(Dim dim);

/// Parses "2500 Ba", "0.4 mmHg", "3 mm", "1e-5 s", or a bare number (taken as already CGS) into
/// CGS. Unit suffixes are case-sensitive (kPa, not kpa). `key` is the full key path used in the
/// message.
/// @throws InputError "solid.material.young: '5 kpa' — unknown unit 'kpa'; accepted: Ba, Pa, ..."
double parse_quantity(std::string_view text, Dim dim, std::string_view key);

}  // namespace urosim
