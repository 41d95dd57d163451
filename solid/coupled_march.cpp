#include "solid/coupled_march.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "common/log.hpp"

namespace urosim::solid {

std::vector<double> point_positions(const geometry::IbPointSet& points,
                                    const std::vector<int>& lumen_nodes,
                                    const std::vector<double>& x) {
  const long n = points.size();
  std::vector<double> out(3 * static_cast<std::size_t>(n), 0.0);
  for (long p = 0; p < n; ++p)
    for (int i = 0; i < 4; ++i) {
      const double w = points.weight[4 * p + i];
      if (w == 0) continue;
      const auto node = static_cast<std::size_t>(lumen_nodes[points.node[4 * p + i]]);
      for (int d = 0; d < 3; ++d)
        out[3 * p + d] += w * x[3 * node + d];
    }
  return out;
}

std::vector<double> point_masses(const geometry::IbPointSet& points,
                                 const std::vector<int>& lumen_nodes, std::span<const double> mass,
                                 std::span<const unsigned char> free) {
  const long n = points.size();
  std::vector<double> node_area(lumen_nodes.size(), 0.0);
  for (long p = 0; p < n; ++p)
    for (int i = 0; i < 4; ++i)
      node_area[static_cast<std::size_t>(points.node[4 * p + i])] +=
          points.weight[4 * p + i] * points.area[static_cast<std::size_t>(p)];
  std::vector<double> out(static_cast<std::size_t>(n));
  for (long p = 0; p < n; ++p) {
    double compliance = 0;  // 1 / m_p
    for (int i = 0; i < 4; ++i) {
      const double w = points.weight[4 * p + i];
      if (w == 0) continue;
      const auto k = static_cast<std::size_t>(points.node[4 * p + i]);
      const auto node = static_cast<std::size_t>(lumen_nodes[k]);
      const double moving = (free[3 * node] + free[3 * node + 1] + free[3 * node + 2]) / 3.0;
      compliance +=
          w * moving * node_area[k] / (mass[node] * points.area[static_cast<std::size_t>(p)]);
    }
    out[static_cast<std::size_t>(p)] =
        compliance > 0 ? 1.0 / compliance : std::numeric_limits<double>::infinity();
  }
  return out;
}

namespace {

std::array<double, 3> at(const std::vector<double>& x, int node) {
  const auto i = 3 * static_cast<std::size_t>(node);
  return {x[i], x[i + 1], x[i + 2]};
}

}  // namespace

std::array<double, 3> quad_normal(const geometry::IbPointSet& points,
                                  const std::vector<int>& lumen_nodes, long p,
                                  const std::vector<double>& x) {
  std::array<std::array<double, 3>, 4> c;
  for (int k = 0; k < 4; ++k)
    c[k] = at(x, lumen_nodes[points.node[4 * p + k]]);
  const std::array<double, 3> a{c[2][0] - c[0][0], c[2][1] - c[0][1], c[2][2] - c[0][2]};
  const std::array<double, 3> b{c[3][0] - c[1][0], c[3][1] - c[1][1], c[3][2] - c[1][2]};
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

LumenPoints::LumenPoints(const geometry::IbPointSet& points, std::vector<int> lumen_nodes,
                         int columns, const std::vector<double>& x_ref, double offset)
    : points_(points), lumen_nodes_(std::move(lumen_nodes)), offset_(offset) {
  UROSIM_CHECK(columns > 0, "coupler: a lumen grid of ", columns, " columns");
  // Into the wall is away from the lumen's axis: from the centre of the point's two rings.
  const std::vector<double> p0 = point_positions(points, lumen_nodes_, x_ref);
  outward_.resize(static_cast<std::size_t>(points.size()));
  for (long p = 0; p < points.size(); ++p) {
    const int ring = points.node[4 * p] / columns;
    std::array<double, 3> centre{};
    for (int r : {ring, ring + 1})
      for (int j = 0; j < columns; ++j) {
        const auto y = at(x_ref, lumen_nodes_[static_cast<std::size_t>(r * columns + j)]);
        for (int d = 0; d < 3; ++d)
          centre[d] += y[d] / (2.0 * columns);
      }
    const auto n = quad_normal(points, lumen_nodes_, p, x_ref);
    double dot = 0;
    for (int d = 0; d < 3; ++d)
      dot += n[d] * (p0[3 * p + d] - centre[d]);
    outward_[static_cast<std::size_t>(p)] = dot >= 0 ? 1 : -1;
  }
}

std::vector<double> LumenPoints::positions(const std::vector<double>& x) const {
  std::vector<double> out = point_positions(points_, lumen_nodes_, x);
  if (offset_ == 0) return out;
  for (long p = 0; p < points_.size(); ++p) {
    const auto n = quad_normal(points_, lumen_nodes_, p, x);
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double s = outward_[static_cast<std::size_t>(p)] * offset_ / len;
    for (int d = 0; d < 3; ++d)
      out[3 * p + d] += s * n[d];
  }
  return out;
}

namespace {

double relative(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  double off = 0, scale = 0;
  for (int d = 0; d < 3; ++d) {
    off = std::max(off, std::abs(a[d] - b[d]));
    scale = std::max({scale, std::abs(a[d]), std::abs(b[d])});
  }
  return scale > 0 ? off / scale : 0.0;
}

}  // namespace

CoupledMarchFigures march_coupled(
    SolidSolver& solver, FluidLoad& load, const geometry::IbPointSet& points,
    const LumenPoints& lumen, coupler::SolidParticipant& participant,
    const coupler::CouplingClock& clock, double end_time, double ramp,
    const std::function<void(const SolidSolver&)>& record,
    const std::function<coupler::LumenState(const std::vector<double>&, double)>& lumen_state) {
  CoupledMarchFigures fig;
  const long windows = std::lround(end_time / clock.fluid_dt());
  const long n = clock.substeps();
  const double dt = clock.fluid_dt(), ds = 1.0 / static_cast<double>(n);
  std::vector<double> impulse;
  for (long w = participant.window(); w < windows; w = participant.window()) {
    load.set_window(clock.window_start(w), dt);
    const SolidState saved = solver.state();
    bool done = false;
    while (!done) {
      // The kicks' impulse over the window against the stated history's over the same
      // fractions, [-1/2N, 1 - 1/2N]: exact for the linear histories the schemes state.
      std::array<double, 3> kicks{}, stated{};
      for (long k = 0; k < n; ++k) {
        const double t = clock.time(w * n + k);
        const double factor = ramp > 0 ? std::min(1.0, (t + clock.solid_dt()) / ramp) : 1.0;
        const double t0 = wall_now();
        solver.step(factor);
        fig.substep_seconds += wall_now() - t0;
        fig.substep_mismatch =
            std::max(fig.substep_mismatch, relative(load.node_total(), load.point_total()));
        const double s = static_cast<double>(k) * ds;
        participant.history().impulse(s - 0.5 * ds, s + 0.5 * ds, dt, impulse);
        for (std::size_t i = 0; i < impulse.size(); ++i)
          stated[i % 3] += factor * impulse[i];
        for (int d = 0; d < 3; ++d)
          kicks[d] += load.node_total()[d] * clock.solid_dt();
      }
      fig.impulse_mismatch = std::max(fig.impulse_mismatch, relative(kicks, stated));
      const double t_end = clock.window_start(w + 1);
      const double factor = ramp > 0 ? std::min(1.0, t_end / ramp) : 1.0;
      const double t1 = wall_now();
      if (participant.wants_lumen()) participant.set_lumen(lumen_state(solver.state().x, t_end));
      done = participant.advance(
          lumen.positions(solver.state().x),
          point_positions(points, lumen.lumen_nodes(), solver.velocity_now(factor)));
      fig.exchange_seconds += wall_now() - t1;
      if (!done) solver.restore(saved);
    }
    fig.substeps += n;
    record(solver);
  }
  participant.finalize();
  return fig;
}

void report_coupling(const coupler::CouplingOptions& options, const coupler::CouplingClock& clock,
                     const coupler::WindowStats& stats, const CoupledMarchFigures& figures,
                     Summary& summary) {
  const bool implicit = options.scheme == coupler::Scheme::kImplicit;
  summary.set("coupling", "scheme", std::string(implicit ? "implicit" : "explicit"));
  summary.set("coupling", "substeps", clock.substeps());
  summary.set("coupling", "substeps_auto", !options.substeps.has_value());
  summary.set("coupling", "solid_dt", clock.solid_dt());
  summary.set("coupling", "fluid_dt", clock.fluid_dt());
  summary.set("coupling", "windows", stats.windows);
  summary.set("coupling", "fluid_steps", stats.iterations);
  summary.set("coupling", "solid_substeps", figures.substeps);
  if (implicit) {
    summary.set("coupling", "iterations_mean",
                stats.windows > 0 ? static_cast<double>(stats.iterations) / stats.windows : 0.0);
    summary.set("coupling", "iterations_max", static_cast<long>(stats.max_iterations));
    summary.set("coupling", "windows_at_iteration_cap", stats.capped);
    summary.set("coupling", "residual_max", stats.max_residual);
    summary.set("coupling", "tolerance", options.tolerance);
  } else {
    summary.set("coupling", "extrapolation", static_cast<long>(options.extrapolation));
  }
  // Where the solid's wall time goes: its substeps (repeats included), and the exchanges, which
  // hold the fluid's step (the solid waits for it).
  summary.set("cost", "coupling_solid_substeps_s", figures.substep_seconds);
  summary.set("cost", "coupling_exchange_and_fluid_s", figures.exchange_seconds);
  summary.set("conservation", "substep_force_mismatch", figures.substep_mismatch);
  summary.set("conservation", "window_impulse_mismatch", figures.impulse_mismatch);
  summary.set("conservation", "spread_force_mismatch", stats.spread_mismatch);
  summary.set("coupling", "robin", options.robin);
}

}  // namespace urosim::solid
