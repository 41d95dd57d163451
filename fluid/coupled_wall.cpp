#include "fluid/coupled_wall.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.hpp"

namespace urosim::fluid {

CoupledWall::CoupledWall(NavierStokes& ns, IbOptions options,
                         coupler::FluidParticipant& participant, bool implicit, bool robin)
    : ns_(ns), ib_(ns, options), participant_(participant), implicit_(implicit), robin_(robin) {
  UROSIM_CHECK(!robin || options.method == IbMethod::kConjugateGradient,
               "coupling.robin: the Robin condition needs fluid.immersed_boundary.method: "
               "conjugate_gradient (or auto)");
}

coupler::WindowAction CoupledWall::receive() {
  std::vector<coupler::RoutedPoint> routed;
  const coupler::WindowAction action = participant_.receive(routed);
  if (action == coupler::WindowAction::kFinish) return action;
  if (action == coupler::WindowAction::kRepeat) {
    ns_.state() = saved_;
    ++repeats_;
  } else if (implicit_) {
    saved_ = ns_.state();
  }
  const Grid& g = ns_.grid();
  const double cube = std::cbrt(g.cell_volume()), rho = ns_.properties().density;
  std::vector<IbPoint> pts(routed.size());
  std::vector<long> ids(routed.size());
  std::vector<std::array<double, 3>> v(routed.size()), f(routed.size()), f_ref(routed.size());
  std::vector<double> give;
  area_.resize(routed.size());
  mass_per_area_ = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < routed.size(); ++p) {
    const auto& r = routed[p];
    pts[p].x = r.x;
    pts[p].volume = r.area * cube;
    UROSIM_CHECK(pts[p].volume > 0, "coupler: IB point ", r.id, " has area ", r.area,
                 " cm2; every point's must be > 0");
    ids[p] = r.id;
    v[p] = r.v;
    area_[p] = r.area;
    // On the wall (dyn) to the forcing's per unit mass on the fluid (cm/s2).
    for (int d = 0; d < 3; ++d) {
      f[p][d] = -r.f[d] / (rho * pts[p].volume);
      f_ref[p][d] = -r.f_ref[d] / (rho * pts[p].volume);
    }
    // Robin (the solid sends the wall's mass at each point): rho W / m.
    if (r.mass > 0) give.push_back(rho * pts[p].volume / r.mass);
    if (r.mass > 0 && std::isfinite(r.mass))
      mass_per_area_ = std::min(mass_per_area_, r.mass / r.area);
  }
  UROSIM_CHECK(give.size() == (robin_ ? routed.size() : 0), "coupler: ", give.size(), " of ",
               routed.size(), " IB points carry a wall mass; the Robin condition needs all, the ",
               "plain one none");
  ib_.set_points(std::move(pts), std::move(ids), std::move(v), std::move(f));
  if (!give.empty()) ib_.set_robin(std::move(give), std::move(f_ref));
  return action;
}

std::vector<std::array<double, 3>> CoupledWall::felt_forces() const {
  const Decomposition& dec = ns_.decomposition();
  const auto& pts = ib_.points();
  const auto& raw = ib_.point_forces();
  std::vector<std::array<double, 3>> out = ib_.felt_forces();
  // The filter keeps what the fluid feels; a uniform shift then gives back the spread total
  // exactly, so what the wall carries is what the fluid felt, reversed.
  std::array<double, 4> mine{}, all{};
  for (std::size_t p = 0; p < out.size(); ++p) {
    for (int d = 0; d < 3; ++d) {
      mine[d] += pts[p].volume * (raw[p][d] - out[p][d]);
    }
    mine[3] += pts[p].volume;
  }
  MPI_Allreduce(mine.data(), all.data(), 4, MPI_DOUBLE, MPI_SUM, dec.comm());
  for (auto& f : out)
    for (int d = 0; d < 3; ++d)
      f[d] += all[d] / all[3];
  return out;
}

IbStepResult CoupledWall::step(double dt) {
  if (robin_ && robin_number_ == 0) {
    // The Robin condition holds the wall by its own inertia, m / (a dt) per unit area; where the
    // fluid's viscous impedance mu / h outweighs that, the wall lets the fluid through (the
    // elastic tube at 10 P, number 0.026: 4.5 times the lumen's volume change leaked).
    double mine = mass_per_area_, all = 0;
    MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_MIN, ns_.decomposition().comm());
    const double h = std::cbrt(ns_.grid().cell_volume()), mu = ns_.properties().viscosity;
    robin_number_ = all * h / (mu * dt);
    if (robin_number_ < 1)
      throw RunError(cat("coupling.robin: the wall's mass per area over the step, ", all / dt,
                         " g/(cm2 s), is below the fluid's viscous impedance mu / h = ", mu / h,
                         " (Robin number ", robin_number_,
                         " < 1): the Robin wall would leak; use coupling.scheme: implicit"));
  }
  const IbStepResult r = ib_.step(dt);
  const double rho = ns_.properties().density;
  const auto& pts = ib_.points();
  // The forcing per unit mass on the fluid (cm/s2) to each point's force on the wall (dyn).
  const auto on_wall = [&](const std::vector<std::array<double, 3>>& f) {
    std::vector<std::array<double, 3>> out(pts.size());
    for (std::size_t p = 0; p < pts.size(); ++p)
      for (int d = 0; d < 3; ++d)
        out[p][d] = -rho * pts[p].volume * f[p][d];
    return out;
  };
  if (!robin_) {
    participant_.send_forces(on_wall(felt_forces()), ib_.total_force());
    return r;
  }
  const auto raw = on_wall(ib_.point_forces());
  participant_.send_forces(on_wall(felt_forces()), ib_.total_force(), &raw);
  return r;
}

long CoupledWall::points() const {
  long mine = static_cast<long>(ib_.points().size()), all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_LONG, MPI_SUM, ns_.decomposition().comm());
  return all;
}

std::array<double, 3> CoupledWall::force_on_wall() const {
  const auto t = ib_.total_force();
  return {-t[0], -t[1], -t[2]};
}

double CoupledWall::max_slip() {
  return ib_.max_slip();
}

}  // namespace urosim::fluid
