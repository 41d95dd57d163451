#include "solid/effects/fluid_load.hpp"

#include "common/error.hpp"

namespace urosim::solid {

FluidLoad::FluidLoad(const geometry::IbPointSet& points, std::vector<int> lumen_nodes,
                     const coupler::ForceHistory& history)
    : points_(points), lumen_nodes_(std::move(lumen_nodes)), history_(history) {
  UROSIM_CHECK(static_cast<int>(lumen_nodes_.size()) == points.node_count,
               "fluid_load: ", lumen_nodes_.size(), " lumen nodes for IB points on ",
               points.node_count);
  grid_forces_.resize(3 * lumen_nodes_.size());
}

void FluidLoad::set_window(double t_start, double dt) {
  UROSIM_CHECK(dt > 0, "fluid_load: a window of ", dt, " s");
  t_start_ = t_start;
  dt_ = dt;
}

void FluidLoad::add_forces(const SolidState&, double t, double load_factor, std::span<double> f) {
  UROSIM_CHECK(dt_ > 0, "fluid_load: no window set before the first step");
  UROSIM_CHECK(history_.size() == static_cast<std::size_t>(3 * points_.size()),
               "fluid_load: ", history_.size(), " force values for ", points_.size(), " IB points");
  history_.at((t - t_start_) / dt_, point_forces_);
  geometry::spread_to_nodes(points_, point_forces_, grid_forces_);
  point_total_ = node_total_ = {0, 0, 0};
  for (std::size_t p = 0; p < point_forces_.size(); ++p)
    point_total_[p % 3] += load_factor * point_forces_[p];
  for (std::size_t i = 0; i < lumen_nodes_.size(); ++i)
    for (int d = 0; d < 3; ++d) {
      const double v = load_factor * grid_forces_[3 * i + d];
      f[3 * static_cast<std::size_t>(lumen_nodes_[i]) + d] += v;
      node_total_[d] += v;
    }
}

}  // namespace urosim::solid
