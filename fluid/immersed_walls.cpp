#include "fluid/immersed_walls.hpp"

#include <cmath>
#include <span>

#include "common/error.hpp"

namespace urosim::fluid {

ImmersedWalls::ImmersedWalls(NavierStokes& ns, IbOptions options, std::vector<Wall> walls)
    : ns_(ns), ib_(ns, options), walls_(std::move(walls)) {
  long total = 0;
  for (const Wall& w : walls_) {
    offset_.push_back(total);
    total += w.size();
    moving_ = moving_ || w.moves();
    for (double f : w.lumen_force())
      lumen_forced_ = lumen_forced_ || f != 0;
  }
  if (lumen_forced_) {
    for (int c = 0; c < 3; ++c)
      lumen_force_[c] = PatchField(centred_boxes(ns.decomposition(), face_centring(c)), 0);
    build_lumen_force(ns.state().time);
    ib_.set_body_forcing(&lumen_force_);
  }
  // The drag outside the lumens of the walls that name one (at rest: built once), from its
  // offset beyond the wall on (in the largest cell size across the wall's axis).
  bool drag = false;
  for (const Wall& w : walls_)
    drag = drag || w.outside_relaxation() > 0;
  if (drag) {
    const Grid& g = ns.grid();
    // Each wall's offset in cm: its cells across its axis.
    std::vector<double> grow;
    for (const Wall& w : walls_) {
      double across = 0;
      for (int d = 0; d < 3; ++d)
        if (d != w.along()) across = std::max(across, g.h(d));
      grow.push_back(w.outside_offset() * across);
    }
    for (int c = 0; c < 3; ++c) {
      damping_[c] = PatchField(centred_boxes(ns.decomposition(), face_centring(c)), 0);
      for (std::size_t q = 0; q < damping_[c].size(); ++q)
        for_each_cell(damping_[c][q].box(), [&](int i, int j, int k) {
          std::array<double, 3> x{g.centre(0, i), g.centre(1, j), g.centre(2, k)};
          x[c] = g.face(c, std::array<int, 3>{i, j, k}[c]);
          double rate = 0;
          for (std::size_t w = 0; w < walls_.size(); ++w)
            if (walls_[w].outside_relaxation() > 0 && !walls_[w].in_lumen(x, 0.0, grow[w]))
              rate = std::max(rate, 1.0 / walls_[w].outside_relaxation());
          damping_[c][q](i, j, k) = rate;
        });
    }
    ns.set_damping(&damping_);
  }
  place(ns.state().time);
}

ImmersedWalls::~ImmersedWalls() {
  ns_.set_damping(nullptr);
}

void ImmersedWalls::place(double t) {
  const Grid& g = ns_.grid();
  const IbTransfer& transfer = ib_.transfer();
  const MPI_Comm comm = ns_.decomposition().comm();
  int me = 0, ranks = 1;
  MPI_Comm_rank(comm, &me);
  MPI_Comm_size(comm, &ranks);
  const double cube = std::cbrt(g.cell_volume());
  const bool half = ib_.options().half_distribution;
  const long total = this->points();
  if (owner_.empty()) owner_.assign(total, -1);
  std::vector<int> owner(total, -1);
  std::vector<IbPoint> points;
  std::vector<long> ids;
  std::vector<std::array<double, 3>> velocity;
  wall_of_.clear();
  area_.clear();
  normal_.clear();
  WallState s;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    walls_[w].place(t, s);
    for (std::size_t p = 0; p < s.x.size(); ++p) {
      bool inside = true;
      for (int d = 0; d < 3; ++d)
        inside = inside && (g.periodic[d] || (s.x[p][d] >= g.lower[d] && s.x[p][d] <= g.upper[d]));
      UROSIM_CHECK(inside, walls_[w].label(), ": point ", p, " at (", s.x[p][0], ", ", s.x[p][1],
                   ", ", s.x[p][2], ") cm at t = ", t,
                   " s lies outside the fluid box; the wall must fit in fluid.grid");
      std::array<double, 3> x = s.x[p];
      for (int d = 0; d < 3; ++d)
        if (g.periodic[d]) {  // the wrapped position: the ownership rule wants it in the box
          const double length = g.upper[d] - g.lower[d];
          x[d] = g.lower[d] + std::fmod(std::fmod(x[d] - g.lower[d], length) + length, length);
        }
      const long id = offset_[w] + static_cast<long>(p);
      owner[id] = transfer.owners().owner(x);
      if (owner[id] != me) continue;
      // Half distribution: the normal into the wall (WallState's) picks the side spread to.
      points.push_back({x, s.area[p] * cube, half ? s.normal[p] : std::array<double, 3>{0, 0, 0}});
      ids.push_back(id);
      velocity.push_back(s.v[p]);
      wall_of_.push_back(static_cast<int>(w));
      area_.push_back(s.area[p]);
      normal_.push_back(s.normal[p]);
    }
  }
  // Every point somewhere: a point no rank holds sits in a removed block.
  long mine = static_cast<long>(ids.size()), all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_LONG, MPI_SUM, comm);
  UROSIM_CHECK(all == total, "immersed walls: ", total - all, " of ", total, " points at t = ", t,
               " s lie in removed blocks of the reduced domain; keep the blocks the walls cross");

  // The last forces: kept by the points that stay, sent with those that leave. Ids ascend in
  // both the old and the new lists, and every rank knows every point's old and new owner.
  const auto& old_ids = ib_.ids();
  const auto& old_force = ib_.point_forces();
  std::vector<int> send_count(ranks, 0), recv_count(ranks, 0);
  std::vector<std::vector<double>> outgoing(ranks);
  for (std::size_t k = 0; k < old_ids.size(); ++k) {
    const int to = owner[old_ids[k]];
    if (to != me && to >= 0) {
      outgoing[to].insert(outgoing[to].end(), old_force[k].begin(), old_force[k].end());
      send_count[to] += 3;
    }
  }
  for (const long id : ids)
    if (owner_[id] != me && owner_[id] >= 0) recv_count[owner_[id]] += 3;
  std::vector<int> send_at(ranks, 0), recv_at(ranks, 0);
  for (int r = 1; r < ranks; ++r) {
    send_at[r] = send_at[r - 1] + send_count[r - 1];
    recv_at[r] = recv_at[r - 1] + recv_count[r - 1];
  }
  std::vector<double> sent, received(recv_at[ranks - 1] + recv_count[ranks - 1]);
  for (const auto& o : outgoing)
    sent.insert(sent.end(), o.begin(), o.end());
  MPI_Alltoallv(sent.data(), send_count.data(), send_at.data(), MPI_DOUBLE, received.data(),
                recv_count.data(), recv_at.data(), MPI_DOUBLE, comm);
  std::vector<std::array<double, 3>> force(ids.size(), {0, 0, 0});
  std::size_t old = 0;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const int from = owner_[ids[k]];
    if (from == me) {
      while (old_ids[old] < ids[k])
        ++old;
      force[k] = old_force[old];
    } else if (from >= 0) {
      const double* f = &received[recv_at[from]];
      force[k] = {f[0], f[1], f[2]};
      recv_at[from] += 3;
    }
  }
  owner_ = std::move(owner);
  ib_.set_points(std::move(points), std::move(ids), std::move(velocity), std::move(force));
}

void ImmersedWalls::build_lumen_force(double t) {
  const Grid& g = ns_.grid();
  const double rho = ns_.properties().density;
  for (int c = 0; c < 3; ++c) {
    auto& f = lumen_force_[c];
    for (std::size_t q = 0; q < f.size(); ++q)
      for_each_cell(f[q].box(), [&](int i, int j, int k) {
        std::array<double, 3> x{g.centre(0, i), g.centre(1, j), g.centre(2, k)};
        x[c] = g.face(c, std::array<int, 3>{i, j, k}[c]);
        double v = 0;
        for (const Wall& w : walls_)
          if (w.lumen_force()[c] != 0 && w.in_lumen(x, t)) v += w.lumen_force()[c] / rho;
        f[q](i, j, k) = v;
      });
  }
}

IbStepResult ImmersedWalls::step(double dt) {
  const double t = ns_.state().time;
  if (moving_) {
    if (lumen_forced_) {
      build_lumen_force(t);
      ib_.set_body_forcing(&lumen_force_);
    }
    place(t + dt);
  }
  return ib_.step(dt);
}

long ImmersedWalls::points() const {
  long n = 0;
  for (const Wall& w : walls_)
    n += w.size();
  return n;
}

double ImmersedWalls::max_wall_speed() const {
  double v = 0;
  for (const Wall& w : walls_)
    v = std::max(v, w.max_speed());
  return v;
}

std::array<double, 3> ImmersedWalls::force_on(int w) const {
  std::array<double, 3> mine{}, all{};
  const double rho = ns_.properties().density;
  const auto& f = ib_.point_forces();
  const auto& pts = ib_.points();
  for (std::size_t p = 0; p < f.size(); ++p)
    if (wall_of_[p] == w)
      for (int d = 0; d < 3; ++d)
        mine[d] -= rho * pts[p].volume * f[p][d];
  MPI_Allreduce(mine.data(), all.data(), 3, MPI_DOUBLE, MPI_SUM, ns_.decomposition().comm());
  return all;
}

double ImmersedWalls::lumen_flow_rate(int w, double at) const {
  const Grid& g = ns_.grid();
  const Wall& wall = walls_[w];
  const int d = wall.along();
  const int face = std::clamp(static_cast<int>(std::lround((at - g.lower[d]) / g.h(d))), 0,
                              g.periodic[d] ? g.cells[d] - 1 : g.cells[d]);
  const double area = g.cell_volume() / g.h(d), t = ns_.state().time;
  double q = 0;
  for_each_value(ns_.state().u[d], [&](int i, int j, int k, double v) {
    const std::array<int, 3> idx{i, j, k};
    if (idx[d] != face) return;
    std::array<double, 3> x{g.centre(0, i), g.centre(1, j), g.centre(2, k)};
    x[d] = g.face(d, idx[d]);
    if (wall.in_lumen(x, t)) q += v * area;
  });
  double all = 0;
  MPI_Allreduce(&q, &all, 1, MPI_DOUBLE, MPI_SUM, ns_.decomposition().comm());
  return all;
}

std::vector<std::array<double, 3>> ImmersedWalls::felt_forces() const {
  return ib_.felt_forces();
}

ImmersedWalls::ShearStress ImmersedWalls::wall_shear_stress(int w) const {
  const double rho = ns_.properties().density;
  const auto f = felt_forces();
  const auto& pts = ib_.points();
  double top = 0, sum[2] = {0, 0};
  for (std::size_t p = 0; p < f.size(); ++p) {
    if (wall_of_[p] != w) continue;
    std::array<double, 3> t{};
    double tn = 0;
    for (int d = 0; d < 3; ++d) {
      t[d] = -rho * pts[p].volume * f[p][d] / area_[p];
      tn += t[d] * normal_[p][d];
    }
    double tau2 = 0;
    for (int d = 0; d < 3; ++d)
      tau2 += (t[d] - tn * normal_[p][d]) * (t[d] - tn * normal_[p][d]);
    top = std::max(top, std::sqrt(tau2));
    sum[0] += std::sqrt(tau2) * area_[p];
    sum[1] += area_[p];
  }
  ShearStress s;
  double all[2];
  MPI_Allreduce(&top, &s.max, 1, MPI_DOUBLE, MPI_MAX, ns_.decomposition().comm());
  MPI_Allreduce(sum, all, 2, MPI_DOUBLE, MPI_SUM, ns_.decomposition().comm());
  s.mean = all[1] > 0 ? all[0] / all[1] : 0.0;
  return s;
}

double ImmersedWalls::max_slip() {
  return ib_.max_slip();
}

}  // namespace urosim::fluid
