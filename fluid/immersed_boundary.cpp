#include "fluid/immersed_boundary.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace urosim::fluid {

namespace {

double max_all(double v, MPI_Comm comm) {
  double all = 0;
  MPI_Allreduce(&v, &all, 1, MPI_DOUBLE, MPI_MAX, comm);
  return all;
}

}  // namespace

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

void ImmersedBoundary::set_points(std::vector<IbPoint> points,
                                  std::vector<std::array<double, 3>> velocity) {
  UROSIM_CHECK(points.size() == velocity.size(), "immersed boundary: ", points.size(),
               " points but ", velocity.size(), " velocities");
  for (const IbPoint& p : points)
    if (transfer_.patch_of(p.x) < 0)
      throw std::logic_error(cat("ImmersedBoundary: the point at (", p.x[0], ", ", p.x[1], ", ",
                                 p.x[2], ") cm is not in this rank's cells"));
  points_ = std::move(points);
  velocity_ = std::move(velocity);
  if (force_.size() != points_.size()) {
    // Other points: the last force is no guess for them.
    force_.assign(points_.size(), {0, 0, 0});
    for (auto& f : force_field_)
      std::fill(f.storage().begin(), f.storage().end(), 0.0);
  }
  interpolated_.resize(points_.size());
  gradient_.resize(points_.size());
  update_.resize(points_.size());
}

IbStepResult ImmersedBoundary::step(double dt) {
  const MPI_Comm comm = ns_.decomposition().comm();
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
  const auto add_spread = [&](const std::vector<std::array<double, 3>>& values) {
    for (auto& f : spread_)
      std::fill(f.storage().begin(), f.storage().end(), 0.0);
    transfer_.spread(points_, values, spread_);
    for (int d = 0; d < 3; ++d)
      for (std::size_t q = 0; q < u[d].size(); ++q)
        for_each_cell(u[d][q].box(), [&](int i, int j, int l) {
          u[d][q](i, j, l) += dt * spread_[d][q](i, j, l);
          force_field_[d][q](i, j, l) += spread_[d][q](i, j, l);
        });
  };
  const auto solve = [&](bool full) {
    result.pressure = ns_.solve_pressure(full || !options_.single_pass ? 0 : 1);
    result.pressure_iterations += result.pressure.iterations;
    solved = true;
  };
  for (int k = 1;; ++k) {
    // The velocity at the points once the last pressure corrects u_bar.
    transfer_.interpolate(u, points_, interpolated_);
    transfer_.interpolate_gradient(ns_.correcting_pressure(), points_, gradient_);
    const double c = ns_.correction_factor();
    double slip = 0;
    for (std::size_t p = 0; p < points_.size(); ++p)
      for (int d = 0; d < 3; ++d) {
        const double missing = velocity_[p][d] - (interpolated_[p][d] - c * gradient_[p][d]);
        slip = std::max(slip, std::abs(missing));
        update_[p][d] = missing / dt;
      }
    result.slip = max_all(slip, comm) / speed;
    result.iterations = k - 1;
    result.converged = result.slip <= options_.tolerance;
    if (result.converged || k > options_.max_iterations) break;
    for (std::size_t p = 0; p < points_.size(); ++p)
      for (int d = 0; d < 3; ++d)
        force_[p][d] += update_[p][d];
    // u_bar += dt D(update) (Eq 2.56), then p from it (Eq 2.57).
    add_spread(update_);
    solve(false);
  }
  if (!solved || options_.single_pass) solve(true);
  ns_.correct();  // Eq 2.58
  return result;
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

}  // namespace urosim::fluid
