#pragma once
/// The wall shear stress on the lumen (thesis 6.4.1, Figs 6.4-6.5) from the fluid's forces at
/// the coupled run's IB points: each point's force on the wall over its area, less the part
/// along the wall's normal (the pressure), is the shear traction. The IB wall has fluid on both
/// sides, so it is the jump across the wall, the lumen's shear and the outside fluid's; with the
/// fluid outside at rest it is the lumen's. Its component around the lumen, nothing in a
/// straight lumen's steady flow, is the forcing's error (the pressure's force at points on a
/// faceted wall is not quite normal to the facets), and the magnitude carries it. Sampled per gap
/// between two rings (the points of its quads): the largest and the area-weighted mean at the gap's
/// mid arc length, into wall_shear_stress.csv (renamed from .part.csv once complete); the run's
/// largest, where and when, into the summary.
#include <array>
#include <filesystem>
#include <optional>
#include <vector>

#include "common/field_writer.hpp"
#include "common/geometry/ib_points.hpp"
#include "common/summary.hpp"

namespace urosim::solid {

class WallShearStress {
 public:
  /// `lumen_nodes` and `columns` as LumenPoints'; per ring its arc length (cm) and its centre
  /// line's unit tangent.
  WallShearStress(const geometry::IbPointSet& points, std::vector<int> lumen_nodes, int columns,
                  std::vector<double> ring_arc_length,
                  std::vector<std::array<double, 3>> ring_tangent);
  /// Opens <out>/wall_shear_stress.part.csv.
  void open(const std::filesystem::path& out);
  /// One sample at t: nodal positions x (3 per node) and each point's force on the wall (3 per
  /// point, dyn).
  void sample(double t, const std::vector<double>& x, const std::vector<double>& force);
  /// results: max_wall_shear_stress (dyn/cm2) with _at_cm and _time_s, and the end state's
  /// mean over the gaps in the middle half of the lumen (wall_shear_stress_middle); the CSV
  /// renamed complete.
  void finish(const std::filesystem::path& out, Summary& summary);

 private:
  const geometry::IbPointSet& points_;
  std::vector<int> lumen_nodes_;
  int columns_;
  std::vector<double> gap_at_, max_, mean_, axial_;
  std::vector<std::array<double, 3>> gap_tangent_;
  double top_ = 0, top_at_ = 0, top_time_ = 0;
  std::optional<CsvWriter> csv_;
};

}  // namespace urosim::solid
