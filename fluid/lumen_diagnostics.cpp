#include "fluid/lumen_diagnostics.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "common/field_writer.hpp"
#include "fluid/derived_fields.hpp"

namespace urosim::fluid {

namespace {

using Kind = geometry::WallShape::Kind;

bool encloses(const Wall& w) {
  const Kind k = w.shape().kind;
  return k == Kind::kTube || k == Kind::kDuct || k == Kind::kChannel || k == Kind::kUreter;
}

// The first of the largest values over the ranks, and the position that comes with it.
std::pair<double, double> max_at(double value, double at, MPI_Comm comm) {
  struct {
    double value;
    int rank;
  } mine{value, 0}, best{};
  MPI_Comm_rank(comm, &mine.rank);
  MPI_Allreduce(&mine, &best, 1, MPI_DOUBLE_INT, MPI_MAXLOC, comm);
  MPI_Bcast(&at, 1, MPI_DOUBLE, best.rank, comm);
  return {best.value, at};
}

// A lumen the fluid's own wall encloses: its axis is a grid direction (the ureter's: its line).
class WallLumen final : public LumenGeometry {
 public:
  WallLumen(const Wall& w, const Grid& g) : w_(w) {
    const double h = std::min({g.h(0), g.h(1), g.h(2)});
    if (w.shape().kind == Kind::kUreter) {
      const auto& lumen = *w.shape().lumen;
      range_ = lumen.segment();
      const int n = std::max(2, static_cast<int>(std::ceil((range_[1] - range_[0]) / h)) + 1);
      for (int k = 0; k < n; ++k) {
        const double s = range_[0] + (range_[1] - range_[0]) * k / (n - 1);
        line_.push_back(lumen.centre(s));
        line_axial_.push_back(s);
      }
      return;
    }
    const int a = w.along();
    range_ = w.shape().kind == Kind::kChannel
                 ? std::array<double, 2>{g.lower[a], g.upper[a]}
                 : std::array<double, 2>{std::max(g.lower[a], w.shape().box[a][0]),
                                         std::min(g.upper[a], w.shape().box[a][1])};
    const int n = std::max(2, static_cast<int>(std::ceil((range_[1] - range_[0]) / h)) + 1);
    for (int k = 0; k < n; ++k) {
      std::array<double, 3> x = w.shape().centre;
      if (w.shape().kind == Kind::kChannel) {
        // The middle plane's line through the box's middle across.
        for (int d = 0; d < 3; ++d)
          if (d != a && d != w.shape().axis) x[d] = 0.5 * (g.lower[d] + g.upper[d]);
      }
      // Periodic ends are one point: stop short of the upper one.
      const double f =
          g.periodic[a] ? static_cast<double>(k) / n : static_cast<double>(k) / (n - 1);
      x[a] = range_[0] + (range_[1] - range_[0]) * f;
      line_.push_back(x);
      line_axial_.push_back(x[a]);
    }
  }
  std::array<double, 2> range() const override { return range_; }
  void centre_line(double, double, std::vector<std::array<double, 3>>& x,
                   std::vector<double>& axial) const override {
    x = line_;
    axial = line_axial_;
  }
  std::optional<LumenPlace> place(const std::array<double, 3>& x, double t,
                                  double inset) const override {
    if (w_.shape().kind == Kind::kUreter) {
      const auto s = w_.shape().lumen->arc_length_of(x);
      if (!s) return std::nullopt;
      const Eigen::Vector3d tangent = w_.shape().lumen->line().tangent(*s);
      return LumenPlace{*s, {tangent[0], tangent[1], tangent[2]}, w_.in_lumen(x, t, -inset)};
    }
    if (!w_.in_lumen(x, t)) return std::nullopt;
    LumenPlace p{x[w_.along()], {0, 0, 0}, w_.in_lumen(x, t, -inset)};
    p.tangent[w_.along()] = 1;
    return p;
  }
  bool moves() const override { return w_.moves(); }
  int along() const override { return w_.shape().kind == Kind::kUreter ? -1 : w_.along(); }

 private:
  const Wall& w_;
  std::array<double, 2> range_{};
  std::vector<std::array<double, 3>> line_;
  std::vector<double> line_axial_;
};

const Wall& lumen_wall(const ImmersedWalls& walls) {
  for (const Wall& w : walls.walls())
    if (encloses(w)) return w;
  throw InputError(
      "diagnostics: lumen_flow needs a wall that encloses a lumen (a tube, duct, channel or "
      "ureter under fluid.effects)");
}

}  // namespace

LumenDiagnostics::LumenDiagnostics(const ImmersedWalls& walls)
    : transfer_(walls.transfer()),
      own_(std::make_unique<WallLumen>(lumen_wall(walls), walls.transfer().grid())),
      lumen_(own_.get()) {
  const Wall& w = lumen_wall(walls);
  const Grid& g = transfer_.grid();
  double across = std::numeric_limits<double>::infinity();
  for (int d = 0; d < 3; ++d)
    if (d != w.along()) across = std::min(across, g.h(d));
  init(across);
}

LumenDiagnostics::LumenDiagnostics(const IbTransfer& transfer, const LumenGeometry& lumen,
                                   std::vector<std::string> contractions)
    : transfer_(transfer), lumen_(&lumen), contractions_(std::move(contractions)) {
  const Grid& g = transfer_.grid();
  fronts_.assign(contractions_.size(), std::numeric_limits<double>::quiet_NaN());
  behind_peak_.assign(contractions_.size(), 0.0);
  behind_peak_time_.assign(contractions_.size(), 0.0);
  // The forcing cannot hold the wall's first rows of points off an open face (README, the
  // coupled tube's test 1): the line's ends within the openings' reach are no urine's figures.
  trim_ = 2 * std::max({g.h(0), g.h(1), g.h(2)});
  init(std::min({g.h(0), g.h(1), g.h(2)}));
}

void LumenDiagnostics::init(double across) {
  band_ = delta_half_width(transfer_.kernel()) * across;
  range_ = lumen_->range();
}

std::vector<LumenDiagnostics::LumenCell> LumenDiagnostics::lumen_cells(const NavierStokes& ns,
                                                                       double t) const {
  const Grid& g = ns.grid();
  std::vector<LumenCell> cells;
  const auto& p = ns.state().p;
  for (std::size_t q = 0; q < p.size(); ++q)
    for_each_cell(p[q].box(), [&](int i, int j, int k) {
      const std::array<double, 3> x{g.centre(0, i), g.centre(1, j), g.centre(2, k)};
      if (const auto at = lumen_->place(x, t, band_))
        cells.push_back({static_cast<int>(q), {i, j, k}, *at});
    });
  return cells;
}

LumenFigures LumenDiagnostics::measure(NavierStokes& ns) {
  ns.apply_boundaries();
  const Grid& g = ns.grid();
  const MPI_Comm comm = ns.decomposition().comm();
  const IbTransfer& transfer = transfer_;
  LumenFigures f;
  f.time = ns.state().time;

  // The centre line: each rank interpolates the points its cells hold.
  std::vector<std::array<double, 3>> line;
  std::vector<double> line_axial;
  lumen_->centre_line(std::min({g.h(0), g.h(1), g.h(2)}), f.time, line, line_axial);
  std::vector<IbPoint> mine;
  std::vector<double> axial;
  for (std::size_t k = 0; k < line.size(); ++k)
    if (transfer.patch_of(line[k]) >= 0 && line_axial[k] >= range_[0] + trim_ &&
        line_axial[k] <= range_[1] - trim_) {
      mine.push_back({line[k], 0.0});
      axial.push_back(line_axial[k]);
    }
  std::vector<std::array<double, 3>> u(mine.size());
  transfer.interpolate(ns.state().u, mine, u);
  double top = -1, top_at = 0;
  for (std::size_t k = 0; k < mine.size(); ++k) {
    const double speed = std::hypot(u[k][0], u[k][1], u[k][2]);
    if (speed > top) {
      top = speed;
      top_at = axial[k];
    }
  }
  std::tie(f.centre_line_max_velocity, f.centre_line_max_at) = max_at(top, top_at, comm);
  // Eq 6.3 on the line: the face gradients interpolated as the velocity is (a lumen cell's own
  // central difference would reach across the wall, where the pressure jumps).
  std::vector<std::array<double, 3>> grad(mine.size());
  transfer.interpolate_gradient(ns.state().p, mine, grad);
  double grad_max = -1, grad_at = 0;
  for (std::size_t k = 0; k < mine.size(); ++k) {
    const double m = std::hypot(grad[k][0], grad[k][1], grad[k][2]);  // Eq 6.3
    if (m > grad_max) {
      grad_max = m;
      grad_at = axial[k];
    }
  }
  std::tie(f.pressure_gradient_max, f.pressure_gradient_max_at) = max_at(grad_max, grad_at, comm);
  f.bolus_velocity_eq_6_2 = 0.5 * f.centre_line_max_velocity;  // Eq 6.2

  // The lumen's cells, in sections along the axis: each cell shares its volume between the two
  // nearest section centres by its distance to them (cloud in cell), so a section counts the
  // same volume whatever the cells' tilt to it (a box count on a curved lumen aliases: 1 or 2
  // layers of cells a section, the flux off by 2x).
  const double width = 2 * std::max({g.h(0), g.h(1), g.h(2)});
  const int slabs = std::max(1, static_cast<int>(std::ceil((range_[1] - range_[0]) / width)));
  const auto slab_of = [&](double a) {
    return std::clamp(static_cast<int>((a - range_[0]) / width), 0, slabs - 1);
  };
  // Per section: volume, axial flux x thickness, backward flux x thickness.
  std::vector<double> sums(3 * static_cast<std::size_t>(slabs), 0.0);
  double reflux[4] = {0, 0, 0, 0};  // backward volume, its axial moment, volume, core volume
  double back_speed = 0;
  const double volume = g.cell_volume();
  // Behind each started contraction: from the next front behind it (or the lumen's start).
  const std::size_t nc = contractions_.size();
  std::vector<double> behind(nc, 0.0), from(nc, -std::numeric_limits<double>::infinity());
  for (std::size_t c = 0; c < nc; ++c)
    for (std::size_t o = 0; o < nc; ++o)
      if (!std::isnan(fronts_[o]) && fronts_[o] < fronts_[c])
        from[c] = std::max(from[c], fronts_[o]);
  // A lumen at rest has the same cells every time; a moving one is found again.
  if (lumen_->moves() || !cells_) cells_ = lumen_cells(ns, ns.state().time);
  for (const LumenCell& cell : *cells_) {
    const LumenPlace* at = &cell.place;
    const auto v = cell_velocity(ns, cell.patch, cell.index[0], cell.index[1], cell.index[2]);
    const double ua = v[0] * at->tangent[0] + v[1] * at->tangent[1] + v[2] * at->tangent[2];
    const double r = std::clamp((at->axial - range_[0]) / width - 0.5, 0.0, slabs - 1.0);
    const int s0 = std::min(static_cast<int>(r), slabs - 1), s1 = std::min(s0 + 1, slabs - 1);
    const double w1 = r - s0, w0 = 1 - w1;
    for (const auto& [s, w] : {std::pair{s0, w0}, std::pair{s1, w1}}) {
      sums[3 * s] += w * volume;
      sums[3 * s + 1] += w * ua * volume;
      if (ua < 0) sums[3 * s + 2] -= w * ua * volume;
    }
    reflux[2] += volume;
    reflux[3] += at->core ? volume : 0.0;
    if (ua < 0 && at->core) {
      reflux[0] += volume;
      reflux[1] += at->axial * volume;
      back_speed = std::max(back_speed, -ua);
      for (std::size_t c = 0; c < nc; ++c)
        if (at->axial <= fronts_[c] && at->axial > from[c]) behind[c] += volume;
    }
  }
  f.front = fronts_;
  f.reflux_behind.assign(nc, 0.0);
  if (nc > 0)
    MPI_Allreduce(behind.data(), f.reflux_behind.data(), static_cast<int>(nc), MPI_DOUBLE, MPI_SUM,
                  comm);
  std::vector<double> all(sums.size());
  MPI_Allreduce(sums.data(), all.data(), static_cast<int>(sums.size()), MPI_DOUBLE, MPI_SUM, comm);
  double reflux_all[4];
  MPI_Allreduce(reflux, reflux_all, 4, MPI_DOUBLE, MPI_SUM, comm);
  f.volume = reflux_all[2];
  f.core_volume = reflux_all[3];
  MPI_Allreduce(&back_speed, &f.reflux_max_speed, 1, MPI_DOUBLE, MPI_MAX, comm);
  f.pressure_gradient_max = std::max(f.pressure_gradient_max, 0.0);
  f.reflux_volume = reflux_all[0];
  f.reflux_centroid = reflux_all[0] > 0 ? reflux_all[1] / reflux_all[0] : 0.0;
  const int at_max = slab_of(f.centre_line_max_at);
  if (all[3 * at_max] > 0) f.bolus_velocity_section_mean = all[3 * at_max + 1] / all[3 * at_max];
  f.flow_rate_middle = all[3 * slab_of(0.5 * (range_[0] + range_[1])) + 1] / width;
  // The flow along the lumen, away from the openings' truncated kernels (3 slabs each end): in
  // steady flow it is one value, unless the wall leaks.
  const int skip = lumen_->along() >= 0 && ns.grid().periodic[lumen_->along()] ? 0 : 3;
  f.flow_rate_min = std::numeric_limits<double>::infinity();
  f.flow_rate_max = -f.flow_rate_min;
  for (int s = skip; s < slabs - skip; ++s) {
    f.flow_rate_min = std::min(f.flow_rate_min, all[3 * s + 1] / width);
    f.flow_rate_max = std::max(f.flow_rate_max, all[3 * s + 1] / width);
  }
  if (f.flow_rate_min > f.flow_rate_max) f.flow_rate_min = f.flow_rate_max = f.flow_rate_middle;
  for (int s = 0; s < slabs; ++s) {
    f.section_at.push_back(range_[0] + (s + 0.5) * width);
    f.section_area.push_back(all[3 * s] / width);
    f.section_flow.push_back(all[3 * s + 1] / width);
    f.section_backflow.push_back(all[3 * s + 2] / width);
  }
  for (int s = 0; s < slabs; ++s)
    if (all[3 * s + 2] / width > f.reflux_max_flow_rate) {
      f.reflux_max_flow_rate = all[3 * s + 2] / width;
      f.reflux_max_flow_rate_at = range_[0] + (s + 0.5) * width;
    }
  return f;
}

LumenFigures LumenDiagnostics::record(NavierStokes& ns) {
  const LumenFigures f = measure(ns);
  if (f.reflux_volume > reflux_peak_) {
    reflux_peak_ = f.reflux_volume;
    reflux_peak_time_ = f.time;
  }
  for (std::size_t c = 0; c < contractions_.size(); ++c)
    if (f.reflux_behind[c] > behind_peak_[c]) {
      behind_peak_[c] = f.reflux_behind[c];
      behind_peak_time_[c] = f.time;
    }
  // The initial pressure is no solution (the faces' pressures meet a field at rest): its
  // gradient counts from the first step on.
  if (ns.state().step > 0 && f.pressure_gradient_max > gradient_peak_) {
    gradient_peak_ = f.pressure_gradient_max;
    gradient_peak_at_ = f.pressure_gradient_max_at;
    gradient_peak_time_ = f.time;
  }
  return f;
}

void LumenDiagnostics::report(NavierStokes& ns, Summary& summary,
                              const std::filesystem::path& sections) {
  const LumenFigures f = record(ns);
  if (!sections.empty()) {
    CsvWriter csv(sections, {"axial_cm", "area_cm2", "flow_rate_cm3_s", "backward_flow_cm3_s"});
    for (std::size_t s = 0; s < f.section_at.size(); ++s)
      csv.row({f.section_at[s], f.section_area[s], f.section_flow[s], f.section_backflow[s]});
  }
  const auto names = columns();
  const auto values = row(f);
  for (std::size_t k = 1; k < names.size(); ++k)
    summary.result("lumen_" + names[k], values[k]);
  summary.result("lumen_reflux_volume_peak", reflux_peak_);
  summary.result("lumen_reflux_volume_peak_time", reflux_peak_time_);
  // The chapter 6 figures (issue 6) under their own names.
  summary.result("max_pressure_gradient", gradient_peak_);
  summary.result("max_pressure_gradient_at_cm", gradient_peak_at_);
  summary.result("max_pressure_gradient_time_s", gradient_peak_time_);
  summary.result("mean_bolus_velocity", f.bolus_velocity_eq_6_2);
  summary.result("mean_bolus_velocity_section_mean", f.bolus_velocity_section_mean);
  for (std::size_t c = 0; c < contractions_.size(); ++c) {
    summary.result("reflux_volume_" + contractions_[c], behind_peak_[c]);
    summary.result("reflux_volume_" + contractions_[c] + "_time_s", behind_peak_time_[c]);
  }
}

std::vector<std::string> LumenDiagnostics::columns() const {
  std::vector<std::string> names{"time",
                                 "centre_line_max_velocity",
                                 "centre_line_max_at",
                                 "bolus_velocity_eq_6_2",
                                 "bolus_velocity_section_mean",
                                 "flow_rate_middle",
                                 "flow_rate_min",
                                 "flow_rate_max",
                                 "pressure_gradient_max",
                                 "pressure_gradient_max_at",
                                 "reflux_volume",
                                 "reflux_centroid",
                                 "reflux_max_speed",
                                 "reflux_max_flow_rate",
                                 "reflux_max_flow_rate_at",
                                 "volume",
                                 "core_volume"};
  for (const auto& c : contractions_) {
    names.push_back("front_" + c);
    names.push_back("reflux_volume_" + c);
  }
  return names;
}

std::vector<double> LumenDiagnostics::row(const LumenFigures& f) const {
  std::vector<double> v{f.time,
                        f.centre_line_max_velocity,
                        f.centre_line_max_at,
                        f.bolus_velocity_eq_6_2,
                        f.bolus_velocity_section_mean,
                        f.flow_rate_middle,
                        f.flow_rate_min,
                        f.flow_rate_max,
                        f.pressure_gradient_max,
                        f.pressure_gradient_max_at,
                        f.reflux_volume,
                        f.reflux_centroid,
                        f.reflux_max_speed,
                        f.reflux_max_flow_rate,
                        f.reflux_max_flow_rate_at,
                        f.volume,
                        f.core_volume};
  for (std::size_t c = 0; c < contractions_.size(); ++c) {
    v.push_back(f.front[c]);
    v.push_back(f.reflux_behind[c]);
  }
  return v;
}

}  // namespace urosim::fluid
