#pragma once
/// Description: a uniform body force m g on every node (lumped mass).
///
/// Usage:
///   - gravity: {acceleration: [0, -981 cm/s2, 0]}
#include <array>

#include "solid/effects/solid_effect.hpp"

namespace urosim::solid {

class Gravity final : public SolidEffect {
 public:
  Gravity(const Node& node, const SolidModel& model);
  std::string label() const override { return "gravity"; }
  unsigned hooks() const override { return kExternalForce; }
  void add_forces(const SolidState& state, double t, double load_factor,
                  std::span<double> f) override;

 private:
  std::array<double, 3> g_;
  std::span<const double> mass_;
};

}  // namespace urosim::solid
