#pragma once
/// The lumen's urodynamics from the fluid field (thesis ch. 4.3 and 6), for the first wall that
/// encloses a lumen (a tube, a duct, a plane channel or the ureter; at rest or moving) or, in a
/// coupled run, the solid's lumen (solid_lumen.hpp), named in a scene by
/// `diagnostics: [lumen_flow]`:
/// - the centre line's largest speed and where (the thesis's mesh-independence variable, 4.3),
///   from the velocity interpolated with the IB kernel at points h apart along the line;
/// - the bolus velocity: Eq 6.2's U_max / 2 (Poiseuille's mean in a round pipe), beside the true
///   section mean Q / A where the maximum is (they differ in a stellate lumen);
/// - the pressure gradient's magnitude (Eq 6.3) on the centre line (the face gradients
///   interpolated as the velocity is; next to the wall the pressure jumps across it): its
///   largest value and where;
/// - reflux: the urine in the lumen moving backwards (its axial velocity, along the line's
///   tangent, below 0): its volume, the axial centroid of it, its fastest speed, and the largest
///   backward flux through a section. Volume, centroid and speed count only the lumen's core,
///   the cells farther from the wall than its kernels reach (half-width x the smallest cell size
///   across the axis): in the band the IB force spreads into, the fluid recirculates a little
///   round the points even in a steady forward flow (the ureter at Domain 1: 0.15 cm3 of it,
///   backward at up to 10% of the centre line's speed), which is no reflux. The section flux
///   counts every lumen cell.
/// - the solid's lumen of a coupled run leaves the centre line's ends out, two (largest) cells
///   from each opening, where the forcing cannot hold the wall's first rows of points;
/// - with the solid's contractions (a coupled run): the reflux behind each, the backward core
///   volume between its front and the next front behind it (or the lumen's start), for waves
///   that travel toward increasing arc length (the ureter's antegrade peristalsis, Fig 6.6).
/// Sections are two (largest) cells apart along the axis: a section's flux is the volume
/// integral of the axial velocity weighted by a hat of that half-width about it (each cell's
/// share going to its two nearest sections), over the spacing: the mean of the flux through the
/// planes near it, the same on a curved lumen whatever the cells' tilt. Positions along the axis
/// are arc lengths on the ureter's line, the axis coordinate otherwise.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/summary.hpp"
#include "fluid/immersed_walls.hpp"
#include "fluid/lumen_geometry.hpp"

namespace urosim::fluid {

struct LumenFigures {
  double time = 0;
  double centre_line_max_velocity = 0;          ///< cm/s
  double centre_line_max_at = 0;                ///< cm along the axis
  double bolus_velocity_eq_6_2 = 0;             ///< U_max / 2 (cm/s)
  double bolus_velocity_section_mean = 0;       ///< Q / A of the section at the maximum (cm/s)
  double flow_rate_middle = 0;                  ///< Q of the section at the axis's middle (cm3/s)
  double flow_rate_min = 0, flow_rate_max = 0;  ///< Q's range along it, 3 slabs off each end
  double pressure_gradient_max = 0;             ///< |grad p| on the line (Eq 6.3), dyn/cm3
  double pressure_gradient_max_at = 0;          ///< cm along the axis
  double reflux_volume = 0;                     ///< cm3 of urine moving backwards
  double reflux_centroid = 0;                   ///< cm along the axis (0 without reflux)
  double reflux_max_speed = 0;                  ///< cm/s
  double reflux_max_flow_rate = 0;              ///< the largest backward flux of a section (cm3/s)
  double reflux_max_flow_rate_at = 0;           ///< cm along the axis
  double volume = 0;                            ///< cm3: the lumen's cells
  double core_volume = 0;  ///< cm3: those beyond the kernels' reach of the wall (reflux counts)
  /// Per contraction: its front (cm; NaN before it starts) and the reflux behind it (cm3).
  std::vector<double> front, reflux_behind;
  /// Per section (lumen_sections.csv): where, its area (cm2), flow and backward flow (cm3/s).
  std::vector<double> section_at, section_area, section_flow, section_backflow;
};

class LumenDiagnostics {
 public:
  /// @throws InputError when no wall encloses a lumen (a cylinder or a sphere only).
  explicit LumenDiagnostics(const ImmersedWalls& walls);
  /// The solid's lumen of a coupled run, measured with the forcing's kernel (`transfer`), its
  /// contractions by name (set_fronts() gives where they are).
  LumenDiagnostics(const IbTransfer& transfer, const LumenGeometry& lumen,
                   std::vector<std::string> contractions);

  /// Where the contractions' fronts are now (cm; NaN: not started), in the constructor's order.
  void set_fronts(std::vector<double> fronts) { fronts_ = std::move(fronts); }
  /// The figures of the field as it stands; fills u's and p's ghosts. Collective.
  LumenFigures measure(NavierStokes& ns);
  /// Measures and keeps the run's largest reflux (its volume and when), per contraction too,
  /// and the largest pressure gradient.
  LumenFigures record(NavierStokes& ns);
  /// results.lumen_*: the end state's figures and the run's largest reflux volume; the issue's
  /// keys (max_pressure_gradient over the run, mean_bolus_velocity at the end, Eq 6.2, and
  /// reflux_volume_<contraction>, the largest behind each); the end state's sections into
  /// `sections` (the leader's, when not empty).
  void report(NavierStokes& ns, Summary& summary, const std::filesystem::path& sections);

  std::vector<std::string> columns() const;  ///< lumen.csv's, in LumenFigures' order
  std::vector<double> row(const LumenFigures& f) const;

 private:
  struct LumenCell {
    int patch;
    std::array<int, 3> index;
    LumenPlace place;  // core: beyond the kernels' reach of the wall, where reflux counts
  };
  void init(double across);
  std::vector<LumenCell> lumen_cells(const NavierStokes& ns, double t) const;
  const IbTransfer& transfer_;
  std::unique_ptr<LumenGeometry> own_;  // a fluid wall's lumen
  const LumenGeometry* lumen_ = nullptr;
  std::vector<std::string> contractions_;
  std::vector<double> fronts_;
  std::array<double, 2> range_{};  // the axial coordinate's extent
  double band_ = 0;                // cm: how far the wall's kernels reach into the lumen
  double trim_ = 0;                // cm of the centre line left out at each end (coupled)
  double reflux_peak_ = 0, reflux_peak_time_ = 0;
  std::vector<double> behind_peak_, behind_peak_time_;  // per contraction
  double gradient_peak_ = 0, gradient_peak_at_ = 0, gradient_peak_time_ = 0;
  std::optional<std::vector<LumenCell>> cells_;  // this rank's lumen cells, kept for a wall at rest
};

}  // namespace urosim::fluid
