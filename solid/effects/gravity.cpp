#include "solid/effects/gravity.hpp"

namespace urosim::solid {

Gravity::Gravity(const Node& node, const SolidModel& model) : mass_(model.mass()) {
  const auto g = node.quantities("acceleration", Dim::acceleration, 3);
  g_ = {g[0], g[1], g[2]};
  node.done();
}

void Gravity::add_forces(const SolidState&, double, double load_factor, std::span<double> f) {
  for (std::size_t i = 0; i < mass_.size(); ++i)
    for (int c = 0; c < 3; ++c)
      f[3 * i + c] += load_factor * mass_[i] * g_[c];
}

}  // namespace urosim::solid
