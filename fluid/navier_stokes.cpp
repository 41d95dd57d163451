#include "fluid/navier_stokes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "common/error.hpp"

namespace urosim::fluid {

namespace {

// Flat access to a field in global indices: at(i, j, k) = data[offset + i + sy j + sz k], so a
// stencil's neighbours are fixed strides away.
struct View {
  const double* data;
  long offset, sy, sz;
  explicit View(const CellField& f)
      : data(f.data().data()),
        sy(f.grown().size(0)),
        sz(static_cast<long>(f.grown().size(0)) * f.grown().size(1)) {
    offset = -(f.grown().lo[0] + sy * f.grown().lo[1] + sz * f.grown().lo[2]);
  }
  long index(int i, int j, int k) const { return offset + i + sy * j + sz * k; }
  long stride(int d) const { return d == 0 ? 1 : d == 1 ? sy : sz; }
};

}  // namespace

NavierStokes::NavierStokes(const Grid& grid, const Decomposition& dec, const BoundaryConditions& bc,
                           FluidProperties properties, StepOptions options, int ghosts)
    : grid_(grid),
      dec_(dec),
      bc_(bc),
      props_(properties),
      exchange_cell_(dec, Centring::kCell, ghosts),
      exchange_face_{GhostExchange(dec, Centring::kFaceX, ghosts),
                     GhostExchange(dec, Centring::kFaceY, ghosts),
                     GhostExchange(dec, Centring::kFaceZ, ghosts)},
      options_(options) {
  const auto faces = [&](int d) { return centred_boxes(dec, face_centring(d)); };
  const std::vector<Box> cells = centred_boxes(dec, Centring::kCell), none;
  for (int d = 0; d < 3; ++d) {
    state_.u[d] = PatchField(faces(d), ghosts);
    state_.h_prev[d] = PatchField(faces(d), 0);
    // Crank-Nicolson's Helmholtz right-hand sides; nothing (no memory) for the explicit step.
    helmholtz_rhs_[d] = PatchField(options.crank_nicolson ? faces(d) : none, 0);
  }
  state_.p = PatchField(cells, ghosts);
  rhs_ = PatchField(cells, 0);
  increment_ = PatchField(options.crank_nicolson ? cells : none, ghosts);
  increment_prev_ = PatchField(options.crank_nicolson ? cells : none, 0);
  UROSIM_CHECK(props_.density > 0, "fluid.density: ", props_.density, " g/cm3 must be > 0");
  UROSIM_CHECK(props_.viscosity > 0, "fluid.viscosity: ", props_.viscosity,
               " P must be > 0 (a dynamic viscosity; water at 37 C: 0.007 P)");
  for (int f = 0; f < 6; ++f) {
    if (grid.periodic[f / 2]) continue;
    const auto t = tangential(f / 2);
    for (int b = 0; b < grid.cells[t[1]]; ++b)
      for (int a = 0; a < grid.cells[t[0]]; ++a) {
        const auto& v = bc.at(f, a, b).velocity;
        for (int d = 0; d < 3; ++d)
          boundary_rate_ = std::max(boundary_rate_, std::abs(v[d]) / grid.h(d));
      }
  }
  StencilProblem poisson;
  poisson.extent = grid.cell_extent();
  poisson.spacing = grid.spacing();
  poisson.ghost = [&bc](int f, int i, int j, int k) { return bc.pressure_rule(f, i, j, k); };
  if (dec.reduced()) poisson.exists = [&dec](int i, int j, int k) { return dec.active(i, j, k); };
  if (options.crank_nicolson)
    for (int f = 0; f < 6; ++f)
      UROSIM_CHECK(
          grid.periodic[f / 2] || !(bc.has(f, BcType::kVelocity) && bc.has(f, BcType::kPressure)),
          "fluid.viscous: crank_nicolson does not take a velocity inflow and a pressure "
          "region on one face (face ",
          f, "); use viscous: explicit");
  poisson_ = make_linear_solver(options.method, dec, cells, std::move(poisson), options.pressure);
}

void NavierStokes::fill_velocity() {
  bc_.set_fixed(state_.u, dec_);
  for (int d = 0; d < 3; ++d)
    exchange_face_[d].fill(state_.u[d]);
  bc_.fill_ghosts(state_.u, dec_);
}

void NavierStokes::fill_pressure(PatchField& p, bool increment) {
  exchange_cell_.fill(p);
  bc_.fill_pressure_ghosts(p, dec_, increment);
}

void NavierStokes::apply_boundaries() {
  fill_velocity();
  fill_pressure(state_.p, false);
}

// H = -div(u_c u) + nu Lap u_c on plane k of the faces of component c (Eqs 2.17-2.18,
// 2.26-2.28), into out (the plane's cells, x fastest). Under Crank-Nicolson out gets the
// convection alone (only it is extrapolated) and half_viscous the explicit half, nu / 2 Lap u_c.
void NavierStokes::compute_h(int c, std::size_t patch, int k, double* out,
                             CellField* half_viscous) const {
  const std::array<const CellField*, 3> u{&state_.u[0][patch], &state_.u[1][patch],
                                          &state_.u[2][patch]};
  const View vc(*u[c]);
  const std::array<View, 3> v{View(*u[0]), View(*u[1]), View(*u[2])};
  const double* uc = u[c]->data().data();
  std::array<const double*, 3> ud{u[0]->data().data(), u[1]->data().data(), u[2]->data().data()};
  const double nu = props_.nu();
  std::array<double, 3> inv_h{}, inv_h2{};
  for (int d = 0; d < 3; ++d) {
    inv_h[d] = 1.0 / grid_.h(d);
    inv_h2[d] = inv_h[d] * inv_h[d];
  }
  const Box& b = state_.h_prev[c][patch].box();
  double* half = nullptr;
  std::optional<View> vh;
  if (half_viscous) {
    vh.emplace(*half_viscous);
    half = half_viscous->data().data();
  }
  for (int j = b.lo[1]; j < b.hi[1]; ++j, out += b.size(0)) {
    const long oc = vc.index(b.lo[0], j, k);
    std::array<long, 3> od{v[0].index(b.lo[0], j, k), v[1].index(b.lo[0], j, k),
                           v[2].index(b.lo[0], j, k)};
    const long oh = vh ? vh->index(b.lo[0], j, k) : 0;
    for (int i = 0; i < b.size(0); ++i) {
      const long n = oc + i;
      double conv = 0, lap = 0;
      for (int d = 0; d < 3; ++d) {
        const long sc = vc.stride(d), sd = v[d].stride(d), sdc = v[d].stride(c);
        const long m = od[d] + i;
        // Fluxes of u_c through the faces of its control volume normal to d: u_c averaged
        // along d, the transporting u_d averaged along c (Eq 2.18).
        const double plus = 0.25 * (uc[n] + uc[n + sc]) * (ud[d][m + sd - sdc] + ud[d][m + sd]);
        const double minus = 0.25 * (uc[n - sc] + uc[n]) * (ud[d][m - sdc] + ud[d][m]);
        conv += (plus - minus) * inv_h[d];
        lap += (uc[n + sc] - 2 * uc[n] + uc[n - sc]) * inv_h2[d];
      }
      if (half) {
        out[i] = -conv;
        half[oh + i] = 0.5 * nu * lap;
      } else {
        out[i] = -conv + nu * lap;
      }
    }
  }
}

// u* on plane k of component c from H^n there (hn, the plane's cells) and H^(n-1); H^n then
// becomes the history.
void NavierStokes::advance_plane(int c, std::size_t q, int k, const double* hn, double r) {
  CellField& uc = state_.u[c][q];
  CellField& hp = state_.h_prev[c][q];
  const bool cn = options_.crank_nicolson;
  const View vp(state_.p[q]);
  const double* p = state_.p[q].data().data();
  const long sp = vp.stride(c);
  const double rho = props_.density, dt = dt_;
  const double inv_h = 1.0 / grid_.h(c), f = props_.body_force[c] / rho;
  const double alpha = cn ? 2.0 / (props_.nu() * dt) : 0.0;
  // CG's start for the Helmholtz solve: u^n + r / D, with r = alpha (explicit_part + 2 viscous)
  // the residual of u^n and D = alpha + 2 sum 1 / h^2 the diagonal off the walls (a Jacobi
  // sweep, its modes all damped). From u^n itself CG took a fifth more iterations at the 64^3
  // cavity; the whole explicit step (1 / alpha for 1 / D) grows the stiff modes once
  // nu dt / h^2 > 1/6, and a steady run then never settles to 1e-13.
  double diagonal = alpha;
  for (int d = 0; d < 3; ++d)
    diagonal += 2.0 / (grid_.h(d) * grid_.h(d));
  const double start = cn ? alpha / diagonal : 0.0;
  Box plane = hp.box();
  plane.lo[2] = k;
  plane.hi[2] = k + 1;
  for_each_cell(plane, [&](int i, int j, int kk) {
    const long m = vp.index(i, j, kk);
    const double grad_prev = (p[m] - p[m - sp]) * inv_h / rho;
    const double h = *hn++;
    const double extrapolated = r > 0 ? beta_ * h - (r / 2) * hp(i, j, kk) : h;
    // Eq 2.39's pressure history, or the whole old gradient of the incremental form.
    const double pressure = cn ? -grad_prev : (r / 2) * grad_prev;
    const double forced = forcing_ ? f + (*forcing_)[c][q](i, j, kk) : f;
    const double explicit_part = dt * (extrapolated + pressure + forced);
    if (cn) {
      CellField& half = helmholtz_rhs_[c][q];
      const double viscous = dt * half(i, j, kk);
      half(i, j, kk) = alpha * (uc(i, j, kk) + explicit_part + viscous);
      uc(i, j, kk) += start * (explicit_part + 2 * viscous);
    } else {
      uc(i, j, kk) += explicit_part;
    }
    hp(i, j, kk) = h;
  });
}

void NavierStokes::predict(double dt) {
  UROSIM_ASSERT(dt > 0);
  const double t0 = wall_now();
  const double r = state_.dt_prev > 0 ? dt / state_.dt_prev : 0.0;
  dt_ = dt;
  beta_ = 1 + r / 2;
  const bool cn = options_.crank_nicolson;
  // u* in place, a plane behind H^n: H^n on plane k reads u^n on planes k - 1 .. k + 1 of every
  // component, so plane k - 1 can take u* once plane k's H^n is made, and H^n needs two planes
  // of storage, not a field (24 bytes a cell).
  for (std::size_t q = 0; q < state_.u[0].size(); ++q) {
    int lo = std::numeric_limits<int>::max(), hi = std::numeric_limits<int>::min();
    std::array<long, 3> plane{};
    for (int c = 0; c < 3; ++c) {
      const Box& b = state_.h_prev[c][q].box();
      lo = std::min(lo, b.lo[2]);
      hi = std::max(hi, b.hi[2]);
      plane[c] = static_cast<long>(b.size(0)) * b.size(1);
      for (auto& buf : plane_h_[c])
        buf.resize(plane[c]);
    }
    const auto holds = [&](int c, int k) {
      const Box& b = state_.h_prev[c][q].box();
      return k >= b.lo[2] && k < b.hi[2] && !b.empty();
    };
    // Every component's plane k before any plane k - 1 moves (H_z on k reads u_x on k - 1).
    for (int k = lo; k <= hi; ++k) {
      for (int c = 0; c < 3; ++c)
        if (k < hi && holds(c, k))
          compute_h(c, q, k, plane_h_[c][k & 1].data(), cn ? &helmholtz_rhs_[c][q] : nullptr);
      for (int c = 0; c < 3; ++c)
        if (k > lo && holds(c, k - 1))
          advance_plane(c, q, k - 1, plane_h_[c][(k - 1) & 1].data(), r);
    }
  }
  if (cn && r != 1.0) increments_ = 0;  // phi scales with dt: no history across a change
  if (cn) {
    // The Poisson solve starts from phi extrapolated in time, 2 phi^n - phi^(n-1), once both
    // were solved at this dt (from phi^n before): 7.45 -> 7.0 PCG iterations a step over the
    // 64^3 cavity's first 20 steps, 7 -> 6 from its 12th. Here, not in solve_pressure(), which
    // the immersed boundary calls several times a step.
    const bool extrapolate = increments_ >= 2;
    for (std::size_t q = 0; q < increment_.size(); ++q) {
      CellField& phi = increment_[q];
      CellField& prev = increment_prev_[q];
      for_each_cell(prev.box(), [&](int i, int j, int k) {
        const double now = phi(i, j, k);
        if (extrapolate) phi(i, j, k) = 2 * now - prev(i, j, k);
        prev(i, j, k) = now;
      });
    }
  }
  const double t1 = wall_now();
  if (cn) {
    // The fixed rows' right-hand sides are read from u: their values, not the start's.
    bc_.set_fixed(state_.u, dec_);
    for (int c = 0; c < 3; ++c)
      viscous_solve(c, dt);
  }
  const double t2 = wall_now();
  if (damping_)
    for (int c = 0; c < 3; ++c)
      for (std::size_t q = 0; q < state_.u[c].size(); ++q) {
        CellField& u = state_.u[c][q];
        const CellField& k = (*damping_)[c][q];
        for_each_cell(k.box(), [&](int i, int j, int l) {
          if (k(i, j, l) > 0) u(i, j, l) /= 1 + dt * k(i, j, l);
        });
      }
  bc_.set_fixed(state_.u, dec_);
  timers_.add("predict", t1 - t0 + wall_now() - t2);
  timers_.add("viscous_solve", t2 - t1);
}

// (alpha - Lap_h) u* = alpha R for component c: the walls' velocities enter as Dirichlet ghosts
// of the tangential components, the given normal velocities as fixed rows (stencil_problem.hpp).
void NavierStokes::viscous_solve(int c, double dt) {
  if (helmholtz_dt_ != dt) {
    for (int e = 0; e < 3; ++e) {
      StencilProblem prob;
      prob.extent = grid_.face_extent(e);
      prob.spacing = grid_.spacing();
      prob.shift = 2.0 / (props_.nu() * dt);
      prob.ghost = [this, e](int f, int i, int j, int k) {
        if (f / 2 == e) return GhostRule::kNeumann;  // beyond a pressure face's unknown
        const std::array<int, 3> idx{i, j, k};
        const auto t = tangential(f / 2);
        const BcType type = bc_.at(f, idx[t[0]], idx[t[1]]).type;
        return type == BcType::kNoSlip || type == BcType::kVelocity ? GhostRule::kDirichlet
                                                                    : GhostRule::kNeumann;
      };
      prob.fixed = [this, e](int i, int j, int k) {
        const std::array<int, 3> idx{i, j, k};
        std::array<int, 3> below = idx;
        below[e] -= 1;
        const bool lower_boundary = !dec_.active(below[0], below[1], below[2]);
        const bool upper_boundary = !dec_.active(i, j, k);
        if (!lower_boundary && !upper_boundary) return false;
        const bool grid_face = !grid_.periodic[e] && (idx[e] == 0 || idx[e] == grid_.cells[e]);
        if (!grid_face) return true;  // next to a removed block: held at zero
        const auto t = tangential(e);
        return bc_.fixed(idx[e] == 0 ? 2 * e : 2 * e + 1, idx[t[0]], idx[t[1]]);
      };
      if (dec_.reduced())
        prob.exists = [this, e](int i, int j, int k) { return dec_.face_exists(e, i, j, k); };
      helmholtz_[e] =
          make_linear_solver(options_.method, dec_, centred_boxes(dec_, face_centring(e)),
                             std::move(prob), options_.viscous);
    }
    helmholtz_dt_ = dt;
  }
  for (std::size_t q = 0; q < state_.u[c].size(); ++q) {
    CellField& b = helmholtz_rhs_[c][q];
    CellField& u = state_.u[c][q];
    const Box& box = b.box();
    for (int d = 0; d < 3; ++d) {
      const double coupling = 1.0 / (grid_.h(d) * grid_.h(d));
      const auto t = tangential(d);
      for (int side = 0; side < 2; ++side) {
        const int f = 2 * d + side;
        const bool grid_face =
            !grid_.periodic[d] && (side == 0 ? box.lo[d] == 0 : box.hi[d] >= grid_.cells[d]);
        if (d == c) {
          // A fixed face keeps its value; the rows next to it take c * value. (A fixed row's
          // neighbours on other patches would be missed: the constructor refuses the one case
          // where that matters, a given inflow next to a pressure region on one face; faces to
          // removed blocks are held at zero.)
          const int face = side == 0 ? box.lo[d] : box.hi[d] - 1;
          std::array<int, 3> probe = box.lo;
          probe[d] = side == 0 ? face - 1 : face;
          if (dec_.active(probe[0], probe[1], probe[2])) continue;
          Box rows = box;
          rows.lo[d] = face;
          rows.hi[d] = face + 1;
          for_each_cell(rows, [&](int i, int j, int k) {
            const std::array<int, 3> idx{i, j, k};
            if (grid_face && !bc_.fixed(f, idx[t[0]], idx[t[1]])) return;
            b(i, j, k) = u(i, j, k);
            for (int a = 0; a < 3; ++a)
              for (int step : {-1, 1}) {
                std::array<int, 3> n = idx;
                n[a] += step;
                if (!box.contains(n[0], n[1], n[2])) continue;
                const bool neighbour_fixed =
                    a == d ? false : !grid_face || bc_.fixed(f, n[t[0]], n[t[1]]);
                if (!neighbour_fixed) b(n[0], n[1], n[2]) += u(i, j, k) / (grid_.h(a) * grid_.h(a));
              }
          });
          continue;
        }
        if (!grid_face) continue;  // removed blocks: free slip, a Neumann ghost
        Box rows = box;
        rows.lo[d] = side == 0 ? 0 : grid_.cells[d] - 1;
        rows.hi[d] = rows.lo[d] + 1;
        for_each_cell(rows, [&](int i, int j, int k) {
          const std::array<int, 3> idx{i, j, k};
          const BoundaryEntry& e = bc_.at(f, idx[t[0]], idx[t[1]]);
          if (e.type == BcType::kNoSlip || e.type == BcType::kVelocity)
            b(i, j, k) += 2 * coupling * e.velocity[c];
        });
      }
    }
  }
  const SolveResult r = helmholtz_[c]->solve(helmholtz_rhs_[c], state_.u[c]);
  if (c == 0) last_viscous_ = {};
  last_viscous_.iterations += r.iterations;
  last_viscous_.relative_residual = std::max(last_viscous_.relative_residual, r.relative_residual);
}

SolveResult NavierStokes::project() {
  const SolveResult result = solve_pressure();
  correct();
  return result;
}

SolveResult NavierStokes::solve_pressure(int max_iterations) {
  const double t0 = wall_now();
  auto& u = state_.u;
  for (int d = 0; d < 3; ++d)
    exchange_face_[d].fill(u[d]);
  // Explicit (Eq 2.40): the pressure itself, b = -rho div u* / (beta dt) + 2 c p_b beside a
  // pressure face. Crank-Nicolson: the increment phi, b = -rho div u* / dt, phi = 0 there.
  const bool cn = options_.crank_nicolson;
  const double step_factor = cn ? dt_ : beta_ * dt_;
  const double scale = props_.density / step_factor;
  for (std::size_t q = 0; q < rhs_.size(); ++q) {
    CellField& rhs = rhs_[q];
    for_each_cell(rhs.box(),
                  [&](int i, int j, int k) { rhs(i, j, k) = -scale * divergence(q, i, j, k); });
    for (int d = 0; d < 3 && !cn; ++d) {
      if (grid_.periodic[d]) continue;
      const double c = 1.0 / (grid_.h(d) * grid_.h(d));
      const auto t = tangential(d);
      for (int side = 0; side < 2; ++side) {
        if (side == 0 ? rhs.box().lo[d] != 0 : rhs.box().hi[d] != grid_.cells[d]) continue;
        Box row = rhs.box();
        row.lo[d] = side == 0 ? 0 : grid_.cells[d] - 1;
        row.hi[d] = row.lo[d] + 1;
        for_each_cell(row, [&](int i, int j, int k) {
          const std::array<int, 3> idx{i, j, k};
          const BoundaryEntry& e = bc_.at(2 * d + side, idx[t[0]], idx[t[1]]);
          if (e.type == BcType::kPressure) rhs(i, j, k) += 2 * c * e.pressure;
        });
      }
    }
  }
  PatchField& solved = cn ? increment_ : state_.p;
  const double t1 = wall_now();
  const SolveResult result = max_iterations > 0
                                 ? poisson_->solve_capped(rhs_, solved, max_iterations)
                                 : poisson_->solve(rhs_, solved);
  const double t2 = wall_now();
  fill_pressure(solved, /*increment=*/cn);
  timers_.add("pressure_solve", t2 - t1);
  timers_.add("correct", t1 - t0 + wall_now() - t2);
  return result;
}

double NavierStokes::correction_factor() const {
  return (options_.crank_nicolson ? dt_ : beta_ * dt_) / props_.density;
}

const PatchField& NavierStokes::correcting_pressure() const {
  return options_.crank_nicolson ? increment_ : state_.p;
}

void NavierStokes::correct() {
  const double t0 = wall_now();
  auto& u = state_.u;
  const bool cn = options_.crank_nicolson;
  const double step_factor = cn ? dt_ : beta_ * dt_;
  const PatchField& solved = correcting_pressure();
  const double rho = props_.density;
  for (int c = 0; c < 3; ++c)
    for (std::size_t q = 0; q < u[c].size(); ++q) {
      const View vp(solved[q]);
      const double* p = solved[q].data().data();
      const long sp = vp.stride(c);
      const double factor = step_factor / (rho * grid_.h(c));
      CellField& uc = u[c][q];
      for_each_cell(uc.box(), [&](int i, int j, int k) {
        const long m = vp.index(i, j, k);
        uc(i, j, k) -= factor * (p[m] - p[m - sp]);
      });
    }
  if (cn) {
    for (std::size_t q = 0; q < state_.p.size(); ++q) {
      CellField& p = state_.p[q];
      const CellField& phi = increment_[q];
      for_each_cell(p.box(), [&](int i, int j, int k) { p(i, j, k) += phi(i, j, k); });
    }
    fill_pressure(state_.p, false);
  }
  fill_velocity();
  if (cn) ++increments_;
  state_.time += dt_;
  state_.step += 1;
  state_.dt_prev = dt_;
  timers_.add("correct", wall_now() - t0);
}

double NavierStokes::divergence(std::size_t q, int i, int j, int k) const {
  const auto& u = state_.u;
  return (u[0][q](i + 1, j, k) - u[0][q](i, j, k)) / grid_.h(0) +
         (u[1][q](i, j + 1, k) - u[1][q](i, j, k)) / grid_.h(1) +
         (u[2][q](i, j, k + 1) - u[2][q](i, j, k)) / grid_.h(2);
}

double NavierStokes::max_divergence() const {
  double m = 0;
  for (std::size_t q = 0; q < state_.p.size(); ++q)
    for_each_cell(state_.p[q].box(),
                  [&](int i, int j, int k) { m = std::max(m, std::abs(divergence(q, i, j, k))); });
  double all = 0;
  MPI_Allreduce(&m, &all, 1, MPI_DOUBLE, MPI_MAX, dec_.comm());
  return all;
}

StepLimits NavierStokes::limits() const {
  double rate = 0;  // max over cells of sum_d |u_d| / h_d
  for (std::size_t q = 0; q < state_.p.size(); ++q) {
    const auto& u0 = state_.u[0][q];
    const auto& u1 = state_.u[1][q];
    const auto& u2 = state_.u[2][q];
    for_each_cell(state_.p[q].box(), [&](int i, int j, int k) {
      const double s = std::max(std::abs(u0(i, j, k)), std::abs(u0(i + 1, j, k))) / grid_.h(0) +
                       std::max(std::abs(u1(i, j, k)), std::abs(u1(i, j + 1, k))) / grid_.h(1) +
                       std::max(std::abs(u2(i, j, k)), std::abs(u2(i, j, k + 1))) / grid_.h(2);
      rate = std::max(rate, s);
    });
  }
  double all = 0;
  MPI_Allreduce(&rate, &all, 1, MPI_DOUBLE, MPI_MAX, dec_.comm());
  return limits_of(all);
}

StepLimits NavierStokes::limits_of(double rate) const {
  // The boundaries' speeds (a lid, an inflow) are the flow's too, before it has them.
  const double all = std::max(rate, boundary_rate_);
  StepLimits l;
  l.convective = all > 0 ? 1.0 / all : std::numeric_limits<double>::infinity();
  double sum = 0;
  for (int d = 0; d < 3; ++d)
    sum += 1.0 / (grid_.h(d) * grid_.h(d));
  l.viscous = options_.crank_nicolson ? std::numeric_limits<double>::infinity()
                                      : 1.0 / (4.0 * props_.nu() * sum);
  return l;
}

FlowScan NavierStokes::scan(double velocity_bound) const {
  const double inf = std::numeric_limits<double>::infinity();
  const std::array<double, 3> h{grid_.h(0), grid_.h(1), grid_.h(2)};
  // max |div u|, the convective rate (limits()), max |u|, a value beyond the bound (0 or 1).
  std::array<double, 4> local{}, all{};
  for (std::size_t q = 0; q < state_.p.size(); ++q) {
    const CellField& p = state_.p[q];
    const View vp(p);
    const std::array<View, 3> v{View(state_.u[0][q]), View(state_.u[1][q]), View(state_.u[2][q])};
    const long s1 = v[1].stride(1), s2 = v[2].stride(2);
    const Box& b = p.box();
    for (int k = b.lo[2]; k < b.hi[2]; ++k)
      for (int j = b.lo[1]; j < b.hi[1]; ++j) {
        const double* u0 = state_.u[0][q].data().data() + v[0].index(b.lo[0], j, k);
        const double* u1 = state_.u[1][q].data().data() + v[1].index(b.lo[0], j, k);
        const double* u2 = state_.u[2][q].data().data() + v[2].index(b.lo[0], j, k);
        const double* pr = p.data().data() + vp.index(b.lo[0], j, k);
        for (int i = 0; i < b.size(0); ++i) {
          const double div = (u0[i + 1] - u0[i]) / h[0] + (u1[i + s1] - u1[i]) / h[1] +
                             (u2[i + s2] - u2[i]) / h[2];
          local[0] = std::max(local[0], std::abs(div));
          const double s = std::max(std::abs(u0[i]), std::abs(u0[i + 1])) / h[0] +
                           std::max(std::abs(u1[i]), std::abs(u1[i + s1])) / h[1] +
                           std::max(std::abs(u2[i]), std::abs(u2[i + s2])) / h[2];
          local[1] = std::max(local[1], s);
          if (!std::isfinite(pr[i])) local[3] = 1;
        }
      }
  }
  double sum = 0;
  for (int c = 0; c < 3; ++c)
    for (const CellField& f : state_.u[c]) {
      const View vf(f);
      const Box& b = f.box();
      for (int k = b.lo[2]; k < b.hi[2]; ++k)
        for (int j = b.lo[1]; j < b.hi[1]; ++j) {
          const double* row = f.data().data() + vf.index(b.lo[0], j, k);
          for (int i = 0; i < b.size(0); ++i) {
            const double x = row[i], a = std::abs(x);
            local[2] = std::max(local[2], a);
            sum += x * x;
            if ((std::isfinite(x) ? a : inf) > velocity_bound) local[3] = 1;
          }
        }
    }
  MPI_Allreduce(local.data(), all.data(), 4, MPI_DOUBLE, MPI_MAX, dec_.comm());
  FlowScan out;
  MPI_Allreduce(&sum, &out.sum_u2, 1, MPI_DOUBLE, MPI_SUM, dec_.comm());
  out.max_divergence = all[0];
  out.limits = limits_of(all[1]);
  out.max_speed = all[2];
  out.beyond_bound = all[3] > 0;
  return out;
}

}  // namespace urosim::fluid
