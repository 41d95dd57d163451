#pragma once
/// The fluid's force on the wall in a coupled run (issue 6): the IB points' forces as the
/// coupling scheme states them over the window (coupler/force_history.hpp), spread to the lumen's
/// nodes with the points' own weights (the transpose of their interpolation), so that at every
/// substep the nodes carry the points' total force. The coupled run turns it on; a solid-only
/// scene has no fluid and no key for it.
#include <array>
#include <vector>

#include "common/geometry/ib_points.hpp"
#include "coupler/force_history.hpp"
#include "solid/effects/solid_effect.hpp"

namespace urosim::solid {

class FluidLoad : public SolidEffect {
 public:
  /// `points`: the lumen's IB points (lumen_ib_points); `lumen_nodes`: the mesh node of each of
  /// their grid nodes (lumen_grid(mesh).node); `history`: 3 values per point, dyn on the wall.
  FluidLoad(const geometry::IbPointSet& points, std::vector<int> lumen_nodes,
            const coupler::ForceHistory& history);

  std::string label() const override { return "fluid_load"; }
  unsigned hooks() const override { return kExternalForce; }

  /// The window the history spans, t_start .. t_start + dt (s): a step's time is its fraction.
  void set_window(double t_start, double dt);
  void add_forces(const SolidState& state, double t, double load_factor,
                  std::span<double> f) override;

  /// The last add_forces' totals over the points and over the nodes (dyn): equal to round-off.
  const std::array<double, 3>& point_total() const { return point_total_; }
  const std::array<double, 3>& node_total() const { return node_total_; }

 private:
  const geometry::IbPointSet& points_;
  std::vector<int> lumen_nodes_;
  const coupler::ForceHistory& history_;
  double t_start_ = 0, dt_ = 0;
  std::vector<double> point_forces_, grid_forces_;
  std::array<double, 3> point_total_{}, node_total_{};
};

}  // namespace urosim::solid
