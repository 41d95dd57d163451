// The scene's coupling block: defaults, each scheme's keys, and the errors that name them.
#include <gtest/gtest.h>

#include <string>

#include "common/error.hpp"
#include "coupler/coupling_options.hpp"

namespace urosim::coupler {
namespace {

CouplingOptions read(const std::string& yaml) {
  return read_coupling(Node(YAML::Load(yaml), ""));
}

std::string error_of(const std::string& yaml) {
  try {
    read(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CouplingOptions, DefaultsAndEachSchemesKeys) {
  const CouplingOptions none = read("scene: x");
  EXPECT_EQ(none.scheme, Scheme::kImplicit);
  EXPECT_FALSE(none.substeps);
  const CouplingOptions e = read("coupling: {scheme: explicit, substeps: 10, extrapolation: 1}");
  EXPECT_EQ(e.scheme, Scheme::kExplicit);
  EXPECT_EQ(*e.substeps, 10);
  EXPECT_EQ(e.extrapolation, 1);
  const CouplingOptions i = read(
      "coupling: {scheme: implicit, substeps: auto, tolerance: 1e-8, max_iterations: 20, "
      "relaxation: 0.3}");
  EXPECT_FALSE(i.substeps);
  EXPECT_EQ(i.tolerance, 1e-8);
  EXPECT_EQ(i.max_iterations, 20);
  EXPECT_EQ(i.relaxation, 0.3);
  EXPECT_EQ(i.acceleration, Acceleration::kQuasiNewton);
  EXPECT_EQ(i.reuse, 0);
  EXPECT_EQ(read("coupling: {acceleration: aitken}").acceleration, Acceleration::kAitken);
  EXPECT_EQ(read("coupling: {acceleration: iqn_ils, reuse: 4}").reuse, 4);
}

TEST(CouplingOptions, AccelerationKeysAreNamedWhenWrong) {
  EXPECT_NE(error_of("coupling: {acceleration: newton}").find("coupling.acceleration"),
            std::string::npos);
  EXPECT_EQ(error_of("coupling: {acceleration: aitken, reuse: 2}"),
            "coupling.reuse: applies to acceleration iqn_ils only");
  EXPECT_EQ(error_of("coupling: {scheme: explicit, reuse: 2}"),
            "coupling.reuse: applies to scheme implicit only");
}

TEST(CouplingOptions, BadKeysAreNamedWithWhatIsAccepted) {
  EXPECT_EQ(error_of("coupling: {scheme: explicit, tolerance: 1e-6}"),
            "coupling.tolerance: applies to scheme implicit only");
  EXPECT_EQ(error_of("coupling: {extrapolation: 1}"),
            "coupling.extrapolation: applies to scheme explicit only");
  EXPECT_EQ(error_of("coupling: {substeps: 0}"),
            "coupling.substeps: 0; accepted: a whole number >= 1 or auto");
  EXPECT_EQ(error_of("coupling: {scheme: explicit, extrapolation: 2}"),
            "coupling.extrapolation: 2; accepted: 0 (the last window's force), 1 (linear)");
  EXPECT_EQ(error_of("coupling: {relaxation: 1.5}"),
            "coupling.relaxation: 1.5; accepted: 0 < relaxation <= 1");
  EXPECT_NE(error_of("coupling: {scheme: semi}").find("coupling.scheme"), std::string::npos);
  EXPECT_NE(error_of("coupling: {substep: 10}").find("did you mean 'substeps'"), std::string::npos);
}

TEST(CouplingOptions, RobinIsTheExplicitSchemesFactorOnTheWallsMass) {
  EXPECT_EQ(read("scene: x").robin, 0.0);
  EXPECT_EQ(read("coupling: {scheme: explicit, robin: 1}").robin, 1.0);
  EXPECT_EQ(read("coupling: {scheme: explicit, robin: 0.5}").robin, 0.5);
  EXPECT_EQ(error_of("coupling: {robin: 1}"), "coupling.robin: applies to scheme explicit only");
  EXPECT_EQ(error_of("coupling: {scheme: explicit, robin: -1}"),
            "coupling.robin: -1; accepted: 0 (the wall's velocity) or a factor > 0 on the "
            "wall's mass (Robin)");
}

}  // namespace
}  // namespace urosim::coupler
