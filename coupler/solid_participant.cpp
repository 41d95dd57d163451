#include "coupler/solid_participant.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace urosim::coupler {

namespace {

constexpr double kAtRestFloor = 1e-3;  // of the fluid's smallest cell: the scale of a still wall
constexpr double kDiverged = 1.0;      // a capped window's residual beyond which the run stops

double max_all(double v, MPI_Comm comm) {
  double out = 0;
  MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_MAX, comm);
  return out;
}

}  // namespace

SolidParticipant::SolidParticipant(const Partner& partner, const CouplingOptions& options,
                                   const CouplingClock& clock)
    : partner_(partner),
      options_(options),
      clock_(clock),
      router_(partner),
      history_(options.scheme == Scheme::kExplicit ? options.extrapolation : 0) {
  if (options.acceleration == Acceleration::kAitken)
    aitken_.emplace(options.relaxation);
  else
    quasi_newton_.emplace(options.relaxation, options.reuse);
  int ranks = 1;
  MPI_Comm_size(partner.local(), &ranks);
  // Aitken's factor is a dot product over every point: one rank holds them all.
  UROSIM_CHECK(options.scheme == Scheme::kExplicit || ranks == 1, "coupling.scheme: implicit ",
               "takes the solid on one rank (launched on ", ranks, "); use solid.threads");
}

WallRequest SolidParticipant::connect() {
  request_ = receive_request(partner_);
  return request_;
}

void SolidParticipant::initialize(std::vector<long> ids, std::vector<double> areas,
                                  const std::vector<double>& x, LumenOutline outline) {
  UROSIM_CHECK(x.size() == 3 * ids.size() && areas.size() == ids.size(), "coupler: ", ids.size(),
               " point ids, ", areas.size(), " areas and ", x.size(), " coordinates");
  outline.points = x;
  send_outline(partner_, outline);
  ownership_ = receive_ownership(partner_);
  ids_ = std::move(ids);
  areas_ = std::move(areas);
  x_ref_ = x;
  f_start_.assign(x.size(), 0.0);
  f_end_ = f_start_;
  history_.begin_window(f_start_);
}

void SolidParticipant::send(WindowAction action, const std::vector<double>& y) {
  int word = static_cast<int>(action);
  MPI_Bcast(&word, 1, MPI_INT, partner_.broadcast_root(), partner_.inter());
  if (action == WindowAction::kFinish) return;
  ++stats_.iterations;
  const double dt = clock_.fluid_dt();
  const std::size_t n = 3 * ids_.size();
  std::vector<RoutedPoint> points(ids_.size());
  for (std::size_t p = 0; p < points.size(); ++p) {
    RoutedPoint& q = points[p];
    q.id = ids_[p];
    q.area = areas_[p];
    for (int d = 0; d < 3; ++d) {
      q.x[d] = y[3 * p + d];
      q.v[d] = y[n + 3 * p + d] / dt;
      // Every iteration of a window starts the fluid's forcing from F_n, so what comes back
      // depends on X~ alone, not on the iterations before it.
      q.f[d] = f_start_[3 * p + d];
      // Robin: the forcing starts where it ended, unfiltered, and that is the force the
      // wall's velocity was computed under (filtered, it lacks the pattern the kernels do not
      // see, which the forcing would build again each step at the Robin condition's cost: a
      // leak through the wall).
      if (!masses_.empty()) q.f[d] = q.f_ref[d] = f_raw_[3 * p + d];
    }
    if (!masses_.empty()) q.mass = options_.robin * masses_[p];
  }
  router_.send_points(*ownership_, points);
  if (request_.lumen_each_window) send_lumen_state(partner_, lumen_);
}

void SolidParticipant::receive() {
  // The fluid's leader says what its points carry in all (dyn on the wall), before the forces.
  double total[3] = {0, 0, 0};
  MPI_Bcast(total, 3, MPI_DOUBLE, 0, partner_.inter());
  const auto forces = router_.receive_forces();
  double sum[3] = {0, 0, 0}, largest = 0;
  for (std::size_t p = 0; p < forces.size(); ++p)
    for (int d = 0; d < 3; ++d) {
      f_end_[3 * p + d] = forces[p][d];
      sum[d] += forces[p][d];
      largest = std::max(largest, std::abs(forces[p][d]));
    }
  if (!masses_.empty()) {
    const auto raw = router_.receive_forces();
    for (std::size_t p = 0; p < raw.size(); ++p)
      for (int d = 0; d < 3; ++d)
        f_raw_[3 * p + d] = raw[p][d];
  }
  double all[3] = {0, 0, 0};
  MPI_Allreduce(sum, all, 3, MPI_DOUBLE, MPI_SUM, partner_.local());
  largest = max_all(largest, partner_.local());
  double off = 0, scale = largest;
  for (int d = 0; d < 3; ++d) {
    off = std::max(off, std::abs(all[d] - total[d]));
    scale = std::max(scale, std::abs(total[d]));
  }
  if (scale > 0) stats_.spread_mismatch = std::max(stats_.spread_mismatch, off / scale);
}

bool SolidParticipant::advance(const std::vector<double>& x_end, const std::vector<double>& v_end) {
  const std::size_t n = x_ref_.size();
  UROSIM_CHECK(x_end.size() == n && v_end.size() == n, "coupler: ", x_end.size(),
               " coordinates and ", v_end.size(), " velocities for ", n);
  // The interface state the fluid gets: X and V dt (a length too, so that one least squares
  // or one Aitken factor weighs both alike).
  std::vector<double> y(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    y[i] = x_end[i];
    y[n + i] = v_end[i] * clock_.fluid_dt();
  }
  const auto finish_window = [&] {
    f_start_ = f_end_;
    history_.begin_window(f_end_);  // F_n+1 starts the next window
    ++stats_.windows;
    stats_.max_iterations = std::max(stats_.max_iterations, iteration_);
    stats_.last_iterations = iteration_;
    iteration_ = 0;
    if (aitken_) aitken_->begin_window();
    if (quasi_newton_) quasi_newton_->begin_window();
    return true;
  };
  if (options_.scheme == Scheme::kExplicit) {
    send(WindowAction::kStep, y);
    receive();
    iteration_ = 1;
    return finish_window();
  }
  if (iteration_ > 0) {
    // The solid's answer to the fluid's force for X~: how far the estimate (X, V dt) still is
    // from it, over the largest displacement from the start (a wall at rest: a thousandth of a
    // cell).
    double r = 0, moved = 0;
    for (std::size_t i = 0; i < n; ++i) {
      // V dt too: with one substep X_n+1 does not depend on the fluid's end force, V does.
      r = std::max({r, std::abs(y[i] - estimate_[i]), std::abs(y[n + i] - estimate_[n + i])});
      moved = std::max(moved, std::abs(y[i] - x_ref_[i]));
    }
    const auto& h = ownership_->spacing();
    const double floor = kAtRestFloor * std::min({h[0], h[1], h[2]});
    const double residual =
        max_all(r, partner_.local()) / std::max(max_all(moved, partner_.local()), floor);
    if (residual < options_.tolerance || iteration_ >= options_.max_iterations) {
      // Off by more than the wall has moved: taking it would go on from a state that is no
      // answer (the coupled ureter's windows grew 0.05, 0.5, 3.2 at the cap before it blew up).
      if (residual >= kDiverged)
        throw RunError(cat("coupling: the window to t = ", (stats_.windows + 1) * clock_.fluid_dt(),
                           " s ended at the cap of ", options_.max_iterations,
                           " iterations off by ", residual,
                           " of the wall's motion since t_0 (tolerance ", options_.tolerance,
                           "): the implicit iterations diverged; raise coupling.max_iterations or ",
                           "lower coupling.relaxation or time.fluid_dt"));
      stats_.last_capped = residual >= options_.tolerance;
      if (stats_.last_capped) ++stats_.capped;
      stats_.last_residual = residual;
      stats_.max_residual = std::max(stats_.max_residual, residual);
      // The fluid's last step (for X~) stands: the next message says so.
      return finish_window();
    }
    if (aitken_)
      aitken_->relax(estimate_, y);
    else
      quasi_newton_->relax(estimate_, y);
    send(WindowAction::kRepeat, estimate_);
  } else {
    estimate_ = y;  // the first estimate: the solid under the held force
    send(WindowAction::kStep, estimate_);
  }
  receive();
  history_.set_estimate(f_end_);
  ++iteration_;
  return false;
}

void SolidParticipant::set_point_masses(std::vector<double> masses) {
  UROSIM_CHECK(options_.scheme == Scheme::kExplicit, "coupler: the Robin condition is the ",
               "explicit scheme's");
  UROSIM_CHECK(masses.size() == ids_.size(), "coupler: ", masses.size(), " point masses for ",
               ids_.size(), " points");
  for (std::size_t p = 0; p < masses.size(); ++p)
    UROSIM_CHECK(masses[p] > 0, "coupler: IB point ", ids_[p], " has mass ", masses[p],
                 " g; the Robin coupling needs every point's > 0");
  masses_ = std::move(masses);
  f_raw_.assign(3 * masses_.size(), 0.0);
}

void SolidParticipant::finalize() {
  send(WindowAction::kFinish, {});
}

}  // namespace urosim::coupler
