// Unit conversion to CGS and the messages for bad units.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/error.hpp"
#include "common/units.hpp"

namespace urosim {
namespace {

// The InputError message of parse_quantity, or "" when it does not throw.
std::string error_of(const std::string& text, Dim dim, const std::string& key = "k") {
  try {
    parse_quantity(text, dim, key);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

struct Case {
  const char* text;
  Dim dim;
  double cgs;
};

TEST(Units, EveryUnitConvertsToCgs) {
  const Case cases[] = {
      {"1 cm", Dim::length, 1.0},
      {"3 mm", Dim::length, 0.3},
      {"2 m", Dim::length, 200.0},
      {"50 um", Dim::length, 5e-3},
      {"2 cm2", Dim::area, 2.0},
      {"1 mm2", Dim::area, 0.01},
      {"1 m2", Dim::area, 1e4},
      {"1e-5 s", Dim::time, 1e-5},
      {"2 ms", Dim::time, 2e-3},
      {"3 us", Dim::time, 3e-6},
      {"1.5 min", Dim::time, 90.0},
      {"4 g", Dim::mass, 4.0},
      {"1 kg", Dim::mass, 1000.0},
      {"1 mg", Dim::mass, 1e-3},
      {"1200 dyn", Dim::force, 1200.0},
      {"1 N", Dim::force, 1e5},
      {"1 mN", Dim::force, 100.0},
      {"2500 Ba", Dim::pressure, 2500.0},
      {"1 Pa", Dim::pressure, 10.0},
      {"5 kPa", Dim::pressure, 50000.0},
      {"4.8 kPa", Dim::pressure, 48000.0},
      {"1 MPa", Dim::pressure, 1e7},
      {"1 mmHg", Dim::pressure, 1333.22387415},
      {"1 cmH2O", Dim::pressure, 980.665},
      {"7 dyn/cm2", Dim::pressure, 7.0},
      {"1 g/cm3", Dim::density, 1.0},
      {"1000 kg/m3", Dim::density, 1.0},
      {"0.01 P", Dim::viscosity, 0.01},
      {"1 cP", Dim::viscosity, 0.01},
      {"1 Pa.s", Dim::viscosity, 10.0},
      {"3.5 cm/s", Dim::velocity, 3.5},
      {"10 mm/s", Dim::velocity, 1.0},
      {"1 m/s", Dim::velocity, 100.0},
      {"-981 cm/s2", Dim::acceleration, -981.0},
      {"9.81 m/s2", Dim::acceleration, 981.0},
      {"5 dyn/cm", Dim::stiffness, 5.0},
      {"1 N/m", Dim::stiffness, 1000.0},
      {"2 1/s", Dim::frequency, 2.0},
      {"50 Hz", Dim::frequency, 50.0},
  };
  for (const Case& c : cases) {
    EXPECT_NEAR(parse_quantity(c.text, c.dim, "k"), c.cgs, 1e-12 * std::abs(c.cgs)) << c.text;
  }
}

TEST(Units, PhysiologicalPressures) {
  EXPECT_NEAR(parse_quantity("0.4 mmHg", Dim::pressure, "k"), 533.29, 0.01);
  EXPECT_DOUBLE_EQ(parse_quantity("5 kPa", Dim::pressure, "k"), 50000.0);
  EXPECT_DOUBLE_EQ(parse_quantity("1 N", Dim::force, "k"), 1e5);
}

TEST(Units, SpacingSignAndBareNumbers) {
  EXPECT_DOUBLE_EQ(parse_quantity("5kPa", Dim::pressure, "k"), 5e4);
  EXPECT_DOUBLE_EQ(parse_quantity("  5   kPa ", Dim::pressure, "k"), 5e4);
  EXPECT_DOUBLE_EQ(parse_quantity("+2 mm", Dim::length, "k"), 0.2);
  EXPECT_DOUBLE_EQ(parse_quantity(".5 s", Dim::time, "k"), 0.5);
  // A bare number is taken as CGS already, in every dimension.
  EXPECT_DOUBLE_EQ(parse_quantity("2500", Dim::pressure, "k"), 2500.0);
  EXPECT_DOUBLE_EQ(parse_quantity("1e-4", Dim::time, "k"), 1e-4);
  EXPECT_DOUBLE_EQ(parse_quantity("0.35", Dim::none, "k"), 0.35);
}

TEST(Units, AcceptedListsAndNames) {
  EXPECT_EQ(accepted_units(Dim::pressure), "Ba, Pa, kPa, MPa, mmHg, cmH2O, dyn/cm2");
  EXPECT_EQ(accepted_units(Dim::time), "s, ms, us, min");
  EXPECT_EQ(accepted_units(Dim::frequency), "1/s, Hz");
  EXPECT_EQ(dim_name(Dim::pressure), "pressure");
  EXPECT_EQ(dim_name(Dim::stiffness), "stiffness");
}

TEST(Units, UnknownUnitNamesKeyValueAndAccepted) {
  EXPECT_EQ(error_of("5 kpa", Dim::pressure, "solid.material.young"),
            "solid.material.young: '5 kpa' — unknown unit 'kpa'; accepted: Ba, Pa, kPa, MPa, mmHg, "
            "cmH2O, dyn/cm2");
}

TEST(Units, WrongDimensionSaysWhatItIs) {
  EXPECT_EQ(error_of("3 mm", Dim::time, "time.end"),
            "time.end: '3 mm' — 'mm' is a length, expected a time; accepted: s, ms, us, min");
  const std::string e = error_of("1 s", Dim::acceleration, "g");
  EXPECT_NE(e.find("'s' is a time, expected an acceleration"), std::string::npos) << e;
  const std::string none = error_of("3 mm", Dim::none, "solid.material.poisson");
  EXPECT_NE(none.find("solid.material.poisson: '3 mm'"), std::string::npos) << none;
  EXPECT_NE(none.find("a bare number"), std::string::npos) << none;
}

TEST(Units, NonNumbersAreErrors) {
  for (const char* bad :
       {"abc Ba", "", "  ", "Ba", "nan Ba", "inf", "-inf Ba", "NaN", "1e999 Ba"}) {
    const std::string e = error_of(bad, Dim::pressure, "fluid.p");
    EXPECT_NE(e.find("fluid.p: '"), std::string::npos) << "'" << bad << "' gave: " << e;
    EXPECT_NE(e.find("accepted: Ba, Pa"), std::string::npos) << e;
  }
  EXPECT_NE(error_of("abc Ba", Dim::pressure).find("not a number"), std::string::npos);
  EXPECT_NE(error_of("nan Ba", Dim::pressure).find("not a finite number"), std::string::npos);
  // Units are case-sensitive; "1/s" needs its space since "51/s" reads as 51 then "/s".
  EXPECT_NE(error_of("1 hz", Dim::frequency).find("unknown unit 'hz'"), std::string::npos);
  EXPECT_NE(error_of("5 k Pa", Dim::pressure).find("unknown unit 'k Pa'"), std::string::npos);
}

}  // namespace
}  // namespace urosim
