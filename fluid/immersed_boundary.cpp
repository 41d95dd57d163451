#include "fluid/immersed_boundary.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "fluid/ghost_exchange.hpp"
#include "fluid/point_pcg.hpp"

namespace urosim::fluid {

namespace {

double max_all(double v, MPI_Comm comm) {
  double all = 0;
  MPI_Allreduce(&v, &all, 1, MPI_DOUBLE, MPI_MAX, comm);
  return all;
}

}  // namespace

IbMethod ib_method(const std::string& name) {
  if (name == "multi_direct") return IbMethod::kMultiDirect;
  if (name == "conjugate_gradient") return IbMethod::kConjugateGradient;
  throw InputError(
      cat("immersed boundary method '", name, "': accepted: multi_direct, conjugate_gradient"));
}

ImmersedBoundary::ImmersedBoundary(NavierStokes& ns, IbOptions options)
    : ns_(ns), options_(options), transfer_(ns.grid(), ns.decomposition(), options.kernel) {
  const int need = delta_ghosts(options.kernel);
  UROSIM_CHECK(ns.state().u[0].ghosts() >= need && ns.state().p.ghosts() >= need,
               "immersed boundary: the fluid's fields carry ", ns.state().p.ghosts(),
               " ghost layers, the kernel needs ", need);
  UROSIM_CHECK(options.tolerance > 0 && options.max_iterations > 0, "immersed boundary: tolerance ",
               options.tolerance, " and max_iterations ", options.max_iterations, " must be > 0");
  for (int c = 0; c < 3; ++c) {
    spread_[c] = PatchField(centred_boxes(ns.decomposition(), face_centring(c)), need);
    force_field_[c] = PatchField(centred_boxes(ns.decomposition(), face_centring(c)), 0);
  }
  ns.set_forcing(&force_field_);
}

ImmersedBoundary::~ImmersedBoundary() {
  ns_.set_forcing(nullptr);
}

void ImmersedBoundary::set_points(std::vector<IbPoint> points, std::vector<long> ids,
                                  std::vector<std::array<double, 3>> velocity,
                                  std::vector<std::array<double, 3>> forces) {
  UROSIM_CHECK(points.size() == velocity.size() && points.size() == ids.size(),
               "immersed boundary: ", points.size(), " points but ", ids.size(), " ids and ",
               velocity.size(), " velocities");
  for (const IbPoint& p : points)
    if (transfer_.patch_of(p.x) < 0)
      throw std::logic_error(cat("ImmersedBoundary: the point at (", p.x[0], ", ", p.x[1], ", ",
                                 p.x[2], ") cm is not in this rank's cells"));
  if (!forces.empty()) {
    UROSIM_CHECK(forces.size() == ids.size(), "immersed boundary: ", forces.size(), " forces for ",
                 ids.size(), " points");
    force_ = std::move(forces);
    ids_ = std::move(ids);
  } else if (ids != ids_) {
    // The last forces by id; both lists ascend when the caller keeps its order, else sort.
    std::vector<std::size_t> order(ids_.size());
    for (std::size_t k = 0; k < order.size(); ++k)
      order[k] = k;
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return ids_[a] < ids_[b]; });
    std::vector<std::array<double, 3>> carried(ids.size(), {0, 0, 0});
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const auto it = std::lower_bound(order.begin(), order.end(), ids[k],
                                       [&](std::size_t a, long id) { return ids_[a] < id; });
      if (it != order.end() && ids_[*it] == ids[k]) carried[k] = force_[*it];
    }
    force_ = std::move(carried);
    ids_ = std::move(ids);
  }
  points_ = std::move(points);
  {
    ScopedTimer t(timers_, "ib_transfer");
    stencils_ = transfer_.stencils(points_);
  }
  velocity_ = std::move(velocity);
  give_.clear();
  reference_.clear();
  respread_ = true;
  interpolated_.resize(points_.size());
  gradient_.resize(points_.size());
  update_.resize(points_.size());
}

void ImmersedBoundary::set_robin(std::vector<double> give,
                                 std::vector<std::array<double, 3>> reference) {
  UROSIM_CHECK(give.size() == reference.size() && (give.empty() || give.size() == points_.size()),
               "immersed boundary: Robin values for ", give.size(), " and ", reference.size(),
               " of ", points_.size(), " points");
  UROSIM_CHECK(give.empty() || options_.method == IbMethod::kConjugateGradient,
               "immersed boundary: the Robin condition (coupling.robin) needs "
               "immersed_boundary.method: conjugate_gradient");
  give_ = std::move(give);
  reference_ = std::move(reference);
}

void ImmersedBoundary::set_body_forcing(const std::array<PatchField, 3>* f) {
  body_ = f;
  respread_ = true;
}

IbStepResult ImmersedBoundary::step(double dt) {
  const MPI_Comm comm = ns_.decomposition().comm();
  if (respread_) {
    for (int d = 0; d < 3; ++d) {
      auto& f = force_field_[d];
      if (body_)
        for (std::size_t q = 0; q < f.size(); ++q)
          for_each_cell(f[q].box(),
                        [&](int i, int j, int l) { f[q](i, j, l) = (*body_)[d][q](i, j, l); });
      else
        std::fill(f.storage().begin(), f.storage().end(), 0.0);
    }
    add_spread(force_, 0.0);
    respread_ = false;
  }
  ns_.predict(dt);
  ns_.apply_boundaries();  // u*'s ghosts, for the first interpolation
  auto& u = ns_.state().u;
  double speed = 0;
  for (int c = 0; c < 3; ++c)
    for_each_value(u[c], [&](int, int, int, double v) { speed = std::max(speed, std::abs(v)); });
  for (const auto& v : velocity_)
    for (double x : v)
      speed = std::max(speed, std::abs(x));
  speed = std::max(max_all(speed, comm), 1e-300);

  IbStepResult result;
  bool solved = false;
  // u* already holds the last step's force (predict() took force_field_): the loop corrects it
  // (a wall at rest in a steady flow: no iteration at all), and the corrections join it.
  const auto solve = [&](bool full) {
    result.pressure = ns_.solve_pressure(full || !options_.single_pass ? 0 : 1);
    result.pressure_iterations += result.pressure.iterations;
    solved = true;
  };
  if (options_.method == IbMethod::kConjugateGradient) {
    krylov_step(dt, speed, result);
    ns_.correct();  // Eq 2.58
    return result;
  }
  for (int k = 1;; ++k) {
    // The velocity at the points once the last pressure corrects u_bar.
    interpolate_both();
    const double c = ns_.correction_factor();
    double slip = 0, change = 0;
    for (std::size_t p = 0; p < points_.size(); ++p)
      for (int d = 0; d < 3; ++d) {
        const double now = interpolated_[p][d] - c * gradient_[p][d];
        const double missing = velocity_[p][d] - now;
        slip = std::max(slip, std::abs(missing));
        // The change since the last iteration: its update's effect, the slip's own change.
        if (k > 1) change = std::max(change, std::abs(missing - dt * update_[p][d]));
        update_[p][d] = missing / dt;
      }
    const double both[2] = {slip, change};
    double all[2];
    MPI_Allreduce(both, all, 2, MPI_DOUBLE, MPI_MAX, comm);
    result.slip = all[0] / speed;
    result.change = all[1] / speed;
    result.iterations = k - 1;
    // Converged when the points hold (slip) or the loop stops moving them (change): points
    // closer than the kernel's resolution leave a slip the grid cannot remove.
    result.converged =
        result.slip <= options_.tolerance || (k > 1 && result.change <= options_.tolerance);
    if (result.converged || k > options_.max_iterations) break;
    for (std::size_t p = 0; p < points_.size(); ++p)
      for (int d = 0; d < 3; ++d)
        force_[p][d] += update_[p][d];
    // u_bar += dt D(update) (Eq 2.56), then p from it (Eq 2.57).
    add_spread(update_, dt);
    solve(false);
  }
  if (!solved || options_.single_pass) solve(true);
  ns_.correct();  // Eq 2.58
  return result;
}

void ImmersedBoundary::interpolate_both() {
  ScopedTimer t(timers_, "ib_transfer");
  transfer_.interpolate(ns_.state().u, stencils_, interpolated_);
  transfer_.interpolate_gradient(ns_.correcting_pressure(), stencils_, gradient_);
}

void ImmersedBoundary::add_spread(const std::vector<std::array<double, 3>>& values, double dt) {
  ScopedTimer t(timers_, "ib_transfer");
  // Into the ghosted scratch (the ghosts' share goes to its owners), then its interior.
  for (auto& f : spread_)
    std::fill(f.storage().begin(), f.storage().end(), 0.0);
  transfer_.spread(points_, stencils_, values, spread_);
  auto& u = ns_.state().u;
  for (int d = 0; d < 3; ++d)
    for (std::size_t q = 0; q < spread_[d].size(); ++q)
      for_each_cell(spread_[d][q].box(), [&](int i, int j, int l) {
        if (dt != 0) u[d][q](i, j, l) += dt * spread_[d][q](i, j, l);
        force_field_[d][q](i, j, l) += spread_[d][q](i, j, l);
      });
}

void ImmersedBoundary::krylov_step(double dt, double speed, IbStepResult& result) {
  // The force update x that leaves the corrected velocity at the points equal to V:
  //   I(P(u* + dt D x)) = V,  i.e.  A x = V - I(P u*),  A x = I(P(dt D x)),
  // P the projection (linear: its pressure has no boundary source beyond what u* brings, so A x
  // is the difference of two projected fields). A is symmetric and semi-definite in the points'
  // W-weighted inner product, and hypre's CG solves it; each product spreads, solves the
  // pressure to its tolerance and interpolates, as one multi-direct iteration does.
  const double c = ns_.correction_factor();
  const std::size_t n = points_.size();
  const auto corrected = [&](std::vector<double>& out) {
    result.pressure = ns_.solve_pressure();
    result.pressure_iterations += result.pressure.iterations;
    interpolate_both();
    out.resize(3 * n);
    for (std::size_t p = 0; p < n; ++p)
      for (int d = 0; d < 3; ++d)
        out[3 * p + d] = interpolated_[p][d] - c * gradient_[p][d];
  };
  std::vector<double> base, b(3 * n), x(3 * n, 0.0), applied(3 * n, 0.0), now;
  corrected(base);
  // Robin: the target gives way by dt give (F - reference), F = force_ + x.
  const auto target = [&](std::size_t p, int d, double x_pd) {
    return give_.empty()
               ? velocity_[p][d]
               : velocity_[p][d] - dt * give_[p] * (force_[p][d] + x_pd - reference_[p][d]);
  };
  for (std::size_t p = 0; p < n; ++p)
    for (int d = 0; d < 3; ++d)
      b[3 * p + d] = target(p, d, 0.0) - base[3 * p + d];
  // Moves u from u* + dt D(applied) to u* + dt D(to).
  const auto move_to = [&](const std::vector<double>& to) {
    for (std::size_t p = 0; p < n; ++p)
      for (int d = 0; d < 3; ++d)
        update_[p][d] = to[3 * p + d] - applied[3 * p + d];
    add_spread(update_, dt);
    applied = to;
  };
  const PointPcg::Apply apply = [&](const std::vector<double>& v, std::vector<double>& out) {
    move_to(v);
    corrected(now);
    for (std::size_t i = 0; i < out.size(); ++i)
      out[i] = now[i] - base[i];
    for (std::size_t p = 0; p < give_.size(); ++p)
      for (int d = 0; d < 3; ++d)
        out[3 * p + d] += dt * give_[p] * v[3 * p + d];
  };
  std::vector<double> weights(n);
  double total_weight = 0;
  for (std::size_t p = 0; p < n; ++p)
    total_weight += weights[p] = points_[p].volume;
  PointPcg pcg(ns_.decomposition().comm(), std::move(weights));
  double all_weight = 0;
  MPI_Allreduce(&total_weight, &all_weight, 1, MPI_DOUBLE, MPI_SUM, ns_.decomposition().comm());
  // The tolerance on the W-weighted RMS slip over the speed.
  const double tolerance = options_.tolerance * speed * std::sqrt(all_weight);
  const PointPcgResult r = pcg.solve(apply, b, x, tolerance, options_.max_iterations);
  result.iterations = r.iterations;
  result.change = r.residual / (speed * std::sqrt(all_weight));
  // The step's force and field at the solution, and the pressure for it.
  // Collective: a rank without points must still join the pressure solve.
  int differs = applied != x || r.iterations == 0, any = 0;
  MPI_Allreduce(&differs, &any, 1, MPI_INT, MPI_MAX, ns_.decomposition().comm());
  if (any) {
    move_to(x);
    corrected(now);
  }
  double slip = 0;
  for (std::size_t p = 0; p < n; ++p)
    for (int d = 0; d < 3; ++d) {
      slip = std::max(slip, std::abs(target(p, d, x[3 * p + d]) - now[3 * p + d]));
      force_[p][d] += x[3 * p + d];
    }
  result.slip = max_all(slip, ns_.decomposition().comm()) / speed;
  result.converged = result.change <= options_.tolerance;
  result.stalled = !result.converged && r.iterations < options_.max_iterations;
}

std::array<double, 3> ImmersedBoundary::total_force() const {
  std::array<double, 3> mine{}, all{};
  const double rho = ns_.properties().density;
  for (std::size_t p = 0; p < points_.size(); ++p)
    for (int d = 0; d < 3; ++d)
      mine[d] += rho * points_[p].volume * force_[p][d];
  MPI_Allreduce(mine.data(), all.data(), 3, MPI_DOUBLE, MPI_SUM, ns_.decomposition().comm());
  return all;
}

std::vector<std::array<double, 3>> ImmersedBoundary::felt_forces() const {
  const Decomposition& dec = ns_.decomposition();
  const IbTransfer& transfer = transfer_;
  const int ghosts = delta_ghosts(transfer.kernel());
  const auto& pts = points_;
  const auto felt = [&](std::span<const std::array<double, 3>> values) {
    std::array<PatchField, 3> f;
    for (int c = 0; c < 3; ++c)
      f[c] = PatchField(centred_boxes(dec, face_centring(c)), ghosts);
    transfer.spread(pts, values, f);
    for (int c = 0; c < 3; ++c)
      GhostExchange(dec, face_centring(c), ghosts).fill(f[c]);
    std::vector<std::array<double, 3>> out(pts.size());
    transfer.interpolate(f, pts, out);
    return out;
  };
  std::vector<std::array<double, 3>> out = felt(force_);
  const std::vector<std::array<double, 3>> one(pts.size(), {1.0, 1.0, 1.0});
  const std::vector<std::array<double, 3>> weight = felt(one);
  for (std::size_t p = 0; p < out.size(); ++p)
    for (int d = 0; d < 3; ++d)
      out[p][d] /= weight[p][d];
  return out;
}

double ImmersedBoundary::max_slip() {
  ns_.apply_boundaries();
  const auto& pts = points_;
  std::vector<std::array<double, 3>> u(pts.size());
  transfer_.interpolate(ns_.state().u, pts, u);
  double m = 0;
  for (std::size_t p = 0; p < pts.size(); ++p)
    for (int d = 0; d < 3; ++d)
      m = std::max(m, std::abs(u[p][d] - velocity_[p][d]));
  double all = 0;
  MPI_Allreduce(&m, &all, 1, MPI_DOUBLE, MPI_MAX, ns_.decomposition().comm());
  return all;
}

}  // namespace urosim::fluid
