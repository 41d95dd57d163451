/// urosim fluid: the staggered-grid Navier-Stokes solver (thesis 2.2) over MPI ranks, alone (a
/// fluid-only scene) or, later, as one side of the coupled run.
///
/// Sample runs:
///   ./run configs/cavity.yaml
///   ./run configs/poiseuille_channel.yaml --set fluid.viscosity=2P --np-fluid 2
///   mpirun -np 2 build/fluid/fluid configs/taylor_green.yaml --out out/tg
#include <HYPRE_utilities.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>

#include "common/cli.hpp"
#include "common/error.hpp"
#include "common/field_writer.hpp"
#include "common/log.hpp"
#include "common/scene.hpp"
#include "common/summary.hpp"
#include "common/xdmf_merge.hpp"
#include "coupler/coupling_options.hpp"
#include "coupler/partner_watch.hpp"
#include "fluid/checkpoint.hpp"
#include "fluid/coupled_wall.hpp"
#include "fluid/derived_fields.hpp"
#include "fluid/fluid_setup.hpp"
#include "fluid/grid_writer.hpp"
#include "fluid/ib_verification.hpp"
#include "fluid/immersed_walls.hpp"
#include "fluid/lumen_diagnostics.hpp"
#include "fluid/solid_lumen.hpp"
#include "fluid/verification.hpp"

namespace fs = std::filesystem;
using namespace urosim;
using namespace urosim::fluid;

namespace {

double max_all(double v, MPI_Comm comm) {
  double out = 0;
  MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_MAX, comm);
  return out;
}

double sum_all(double v, MPI_Comm comm) {
  double out = 0;
  MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_SUM, comm);
  return out;
}

void set_initial(NavierStokes& ns, const InitialCondition& init) {
  const Grid& g = ns.grid();
  auto& u = ns.state().u;
  if (init.kind == InitialCondition::Kind::kUniform)
    for (int c = 0; c < 3; ++c)
      assign(u[c], [&](int, int, int) { return init.velocity[c]; });
  if (init.kind == InitialCondition::Kind::kTaylorGreen) {
    const double k = 2 * M_PI / (g.upper[0] - g.lower[0]), a = init.amplitude;
    const double rho = ns.properties().density;
    assign(u[0], [&](int i, int j, int) {
      return -a * std::cos(k * (g.face(0, i) - g.lower[0])) *
             std::sin(k * (g.centre(1, j) - g.lower[1]));
    });
    assign(u[1], [&](int i, int j, int) {
      return a * std::sin(k * (g.centre(0, i) - g.lower[0])) *
             std::cos(k * (g.face(1, j) - g.lower[1]));
    });
    assign(ns.state().p, [&](int i, int j, int) {
      return -rho * a * a / 4 *
             (std::cos(2 * k * (g.centre(0, i) - g.lower[0])) +
              std::cos(2 * k * (g.centre(1, j) - g.lower[1])));
    });
  }
  ns.apply_boundaries();
}

std::vector<CheckpointField> checkpoint_fields(NavierStokes& ns) {
  auto& st = ns.state();
  const Grid& g = ns.grid();
  std::vector<CheckpointField> f;
  const char* names[3] = {"u", "v", "w"};
  for (int c = 0; c < 3; ++c) {
    const Box e = g.face_extent(c);
    f.push_back({names[c], &st.u[c], {e.hi[0], e.hi[1], e.hi[2]}});
    f.push_back({cat("h_prev_", names[c]), &st.h_prev[c], {e.hi[0], e.hi[1], e.hi[2]}});
  }
  f.push_back({"p", &st.p, g.cells});
  return f;
}

/// Where the velocity or pressure is not finite or beyond the bound: "u_y = nan at face (3, 4,
/// 5), (0.1, 0.2, 0.3) cm", or "" when all is well. Collective.
std::string blow_up(const NavierStokes& ns, double bound) {
  const Grid& g = ns.grid();
  const auto& st = ns.state();
  double worst = 0;  // inf for a NaN
  std::string where;
  const char* names[3] = {"u_x", "u_y", "u_z"};
  for (int c = 0; c < 3; ++c)
    for_each_value(st.u[c], [&](int i, int j, int k, double v) {
      const double bad = std::isfinite(v) ? std::abs(v) : std::numeric_limits<double>::infinity();
      if (bad > bound && bad > worst) {
        worst = bad;
        std::array<double, 3> x{g.centre(0, i), g.centre(1, j), g.centre(2, k)};
        x[c] = g.face(c, std::array<int, 3>{i, j, k}[c]);
        where = cat(names[c], " = ", v, " cm/s at face (", i, ", ", j, ", ", k, "), (", x[0], ", ",
                    x[1], ", ", x[2], ") cm");
      }
    });
  for_each_value(st.p, [&](int i, int j, int k, double v) {
    if (!std::isfinite(v) && worst < std::numeric_limits<double>::infinity()) {
      worst = std::numeric_limits<double>::infinity();
      where = cat("p = ", v, " at cell (", i, ", ", j, ", ", k, ")");
    }
  });
  struct {
    double value;
    int rank;
  } mine{worst, ns.decomposition().rank()}, top{};
  MPI_Allreduce(&mine, &top, 1, MPI_DOUBLE_INT, MPI_MAXLOC, ns.decomposition().comm());
  if (top.value == 0) return "";
  int n = static_cast<int>(where.size());
  MPI_Bcast(&n, 1, MPI_INT, top.rank, ns.decomposition().comm());
  where.resize(n);
  MPI_Bcast(where.data(), n, MPI_CHAR, top.rank, ns.decomposition().comm());
  return where;
}

double max_speed(const NavierStokes& ns) {
  double m = 0;
  for (const auto& c : ns.state().u)
    for_each_value(c, [&](int, int, int, double v) { m = std::max(m, std::abs(v)); });
  return max_all(m, ns.decomposition().comm());
}

// Half rho u^2 over the faces, each face standing for a cell volume, from sum u^2 there.
double kinetic_energy(const NavierStokes& ns, double sum_u2) {
  return 0.5 * ns.properties().density * ns.grid().cell_volume() * sum_u2;
}

double kinetic_energy(const NavierStokes& ns) {
  double e = 0;
  for (const auto& c : ns.state().u)
    for_each_value(c, [&](int, int, int, double v) { e += v * v; });
  return kinetic_energy(ns, sum_all(e, ns.decomposition().comm()));
}

/// The cell-centred velocity and pressure at a point (the cell that holds it; zero in a removed
/// block). Collective.
std::array<double, 4> probe(const NavierStokes& ns, const Probe& p) {
  const Grid& g = ns.grid();
  std::array<int, 3> c{};
  for (int d = 0; d < 3; ++d)
    c[d] = std::clamp(static_cast<int>((p.at[d] - g.lower[d]) / g.h(d)), 0, g.cells[d] - 1);
  std::array<double, 4> v{}, all{};
  const auto& patches = ns.decomposition().patches();
  for (std::size_t q = 0; q < patches.size(); ++q)
    if (patches[q].contains(c[0], c[1], c[2])) {
      const auto u = cell_velocity(ns, q, c[0], c[1], c[2]);
      std::copy(u.begin(), u.end(), v.begin());
      v[3] = ns.state().p[q](c[0], c[1], c[2]);
    }
  MPI_Allreduce(v.data(), all.data(), 4, MPI_DOUBLE, MPI_SUM, ns.decomposition().comm());
  return all;
}

/// A copy of u and p: the last good step, written if the next one blows up. In single precision
/// (16 bytes a cell, not 32) unless a steady-state test needs the exact change per step.
template <typename Real>
struct SavedState {
  std::array<std::vector<std::vector<Real>>, 3> u;
  std::vector<std::vector<Real>> p;
  double time = 0;
  static void save(const PatchField& f, std::vector<std::vector<Real>>& to) {
    to.resize(f.size());
    for (std::size_t q = 0; q < f.size(); ++q)
      to[q].assign(f[q].data().begin(), f[q].data().end());
  }
  static void restore(const std::vector<std::vector<Real>>& from, PatchField& f) {
    for (std::size_t q = 0; q < f.size(); ++q)
      std::copy(from[q].begin(), from[q].end(), f[q].data().begin());
  }
  void save(const FlowState& s) {
    for (int c = 0; c < 3; ++c)
      save(s.u[c], u[c]);
    save(s.p, p);
    time = s.time;
  }
  void restore(FlowState& s) const {
    for (int c = 0; c < 3; ++c)
      restore(u[c], s.u[c]);
    restore(p, s.p);
    s.time = time;
  }
  /// max |u - saved u| over this rank's values.
  double change(const FlowState& s) const {
    double m = 0;
    for (int c = 0; c < 3; ++c)
      for (std::size_t q = 0; q < s.u[c].size(); ++q) {
        const auto& now = s.u[c][q].data();
        for (std::size_t n = 0; n < now.size(); ++n)
          m = std::max(m, std::abs(now[n] - static_cast<double>(u[c][q][n])));
      }
    return m;
  }
};

int run(const CommandLine& args, MPI_Comm comm, Summary& summary, fs::path& out,
        const coupler::Partner* partner) {
  const double t_start = wall_now();
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const bool leader = rank == 0;

  // 1. The scene, checked key by key.
  const Scene scene = Scene::load(args.scene, args.overrides);
  out = out_dir(args, &scene);
  summary = Summary(scene.name());
  const Node root = scene.root();
  root.has("scene");
  root.has("resolution");  // applied by Scene::load
  root.has("solid");
  std::optional<coupler::CouplingOptions> coupling;
  if (partner) coupling = coupler::read_coupling(root);
  root.has("coupling");
  // Coupled: the solid's lumen arrives once the grid is read; its ends open on the faces.
  std::unique_ptr<coupler::FluidParticipant> participant;
  if (partner) participant = std::make_unique<coupler::FluidParticipant>(*partner);
  FluidSetup s = read_fluid_setup(root, size, scene.file().parent_path(),
                                  participant ? SolidWallQuery([&](const coupler::WallRequest& r) {
                                    return participant->connect(r);
                                  })
                                              : SolidWallQuery());
  UROSIM_CHECK(!partner || s.dt, "time.fluid_dt: a coupled run takes a fixed step (a whole ",
               "number of solid steps); give a value, not auto");
  UROSIM_CHECK(!partner || (s.max_steps == 0 && !s.steady), "time: a coupled run ends at ",
               "time.end, where the solid ends it; max_steps and steady_tolerance are for ",
               "fluid-only scenes");
  if (auto o = root.optional_child("output")) {
    o->has("dir");
    o->done();
  }
  root.done();

  // 2. The grid over the ranks, the solver, the initial state (or a restart).
  const auto dec_ptr =
      s.blocks ? std::make_unique<Decomposition>(comm, s.grid.cells, s.grid.periodic,
                                                 s.blocks->size, s.blocks->active)
               : std::make_unique<Decomposition>(comm, s.grid.cells, s.grid.periodic, s.dims);
  const Decomposition& dec = *dec_ptr;
  NavierStokes ns(s.grid, dec, *s.boundaries, s.properties, s.step,
                  s.ib ? delta_ghosts(s.ib->kernel) : 1);
  set_initial(ns, s.initial);
  if (s.restart) {
    std::map<std::string, double> scalars{{"time", 0}, {"step", 0}, {"dt_prev", 0}};
    read_checkpoint(*s.restart, dec, checkpoint_fields(ns), scalars);
    ns.state().time = scalars["time"];
    ns.state().step = std::lround(scalars["step"]);
    ns.state().dt_prev = scalars["dt_prev"];
    ns.apply_boundaries();
    if (leader)
      log_info("fluid: restarted from ", s.restart->string(), " at t = ", ns.state().time,
               " s, step ", ns.state().step);
  }
  // The walls, when the scene names any: only then the points, the kernel's ghosts, the loop.
  std::unique_ptr<ImmersedWalls> walls;
  if (s.ib && !partner) walls = std::make_unique<ImmersedWalls>(ns, *s.ib, std::move(s.walls));
  // Coupled: the solid's lumen is the wall; the solid learns which rank owns which cells.
  std::unique_ptr<CoupledWall> coupled;
  if (partner) {
    participant->initialize(ownership(s.grid, dec));
    coupled = std::make_unique<CoupledWall>(ns, *s.ib, *participant,
                                            coupling->scheme == coupler::Scheme::kImplicit,
                                            coupling->robin > 0);
  }
  const double h_min = std::min({s.grid.h(0), s.grid.h(1), s.grid.h(2)});
  // A wall may move at most one cell a step: the kernel then still overlaps its last place.
  const double wall_limit = walls && walls->max_wall_speed() > 0
                                ? h_min / walls->max_wall_speed()
                                : std::numeric_limits<double>::infinity();
  if (s.dt)
    UROSIM_CHECK(*s.dt <= wall_limit, "time.fluid_dt: ", *s.dt, " s moves the wall ",
                 *s.dt / wall_limit, " cells a step (its fastest point, ", walls->max_wall_speed(),
                 " cm/s, h = ", h_min, " cm); the limit is one cell: use fluid_dt <= ", wall_limit,
                 " s");
  const StepLimits limits0 = ns.limits();
  if (s.dt)
    UROSIM_CHECK(*s.dt <= limits0.smallest(), "time.fluid_dt: ", *s.dt,
                 " s is above the stable limit ", limits0.smallest(), " s (convective ",
                 limits0.convective, " s at Courant 1, viscous ", limits0.viscous,
                 " s for explicit AB2); use fluid_dt <= ", limits0.smallest(), " s or auto");
  if (leader) {
    fs::create_directories(out);
    std::ofstream echo(out / "scene.yaml");
    echo << scene.dump() << "\n";
    const std::string layout =
        dec.reduced()
            ? cat(dec.all_patches().size(), " active blocks, ", dec.active_cells(), " cells")
            : cat(dec.dims()[0], " x ", dec.dims()[1], " x ", dec.dims()[2]);
    log_info("fluid: ", s.grid.cells[0], " x ", s.grid.cells[1], " x ", s.grid.cells[2],
             " cells on ", size, " rank(s) (", layout, "), viscous limit ", limits0.viscous, " s");
  }
  MPI_Barrier(comm);
  const double setup_seconds = wall_now() - t_start;
  summary.set("resolution", "fluid_cells", dec.active_cells());
  if (dec.reduced()) {
    summary.set("resolution", "fluid_box_cells", s.grid.num_cells());
    summary.set("resolution", "fluid_blocks", static_cast<long>(dec.all_patches().size()));
  }
  summary.set("resolution", "fluid_ranks", static_cast<long>(size));

  // 3. Outputs: fields (HDF5 + XDMF), the series and the probes (CSV, the leader).
  GridWriter fields(dec, s.grid.lower, s.grid.spacing(), out, "fields");
  const auto write_fields = [&] { fields.write(ns.state().time, derived_fields(ns)); };
  std::vector<std::string> columns{"time_s",
                                   "dt_s",
                                   "max_velocity",
                                   "kinetic_energy",
                                   "pressure_iterations",
                                   "pressure_residual",
                                   "max_divergence"};
  for (const auto& p : s.planes)
    columns.push_back("flow_rate_" + p.name);
  std::vector<std::string> probe_columns{"time_s"};
  for (const auto& p : s.probes)
    for (const char* q : {"_u", "_v", "_w", "_p"})
      probe_columns.push_back(p.name + q);
  std::unique_ptr<CsvWriter> series, probes, lumen_csv;
  // The lumen's urodynamics (diagnostics: [lumen_flow]), in lumen.csv at every series row.
  // Coupled, the lumen is the solid's, as it was for the last step taken.
  std::unique_ptr<LumenDiagnostics> lumen;
  std::unique_ptr<SolidLumen> solid_lumen;
  if (std::find(s.verifications.begin(), s.verifications.end(), "lumen_flow") !=
      s.verifications.end()) {
    if (coupled) {
      solid_lumen = std::make_unique<SolidLumen>(*s.solid_lumen);
      lumen = std::make_unique<LumenDiagnostics>(coupled->ib().transfer(), *solid_lumen,
                                                 s.solid_lumen->contractions);
    } else {
      lumen = std::make_unique<LumenDiagnostics>(*walls);
    }
  }
  if (leader) {
    series = std::make_unique<CsvWriter>(out / "series.csv", columns);
    if (!s.probes.empty()) probes = std::make_unique<CsvWriter>(out / "probes.csv", probe_columns);
    if (lumen) lumen_csv = std::make_unique<CsvWriter>(out / "lumen.csv", lumen->columns());
  }
  const double series_every = s.series_every > 0 ? s.series_every : s.end_time / 200;
  double next_series = ns.state().time, next_fields = ns.state().time + s.fields_every,
         next_checkpoint = ns.state().time + s.checkpoint_every;
  SolveResult last{};
  double last_div = 0;
  const auto record = [&](double dt, double vmax, double ke) {
    std::vector<double> row{
        ns.state().time,        dt,      vmax, ke, static_cast<double>(last.iterations),
        last.relative_residual, last_div};
    for (const auto& p : s.planes)
      row.push_back(flow_rate_within(ns, p.normal, p.at, p.centre, p.radius));
    if (series) series->row(row);
    if (!s.probes.empty()) {
      std::vector<double> prow{ns.state().time};
      for (const auto& p : s.probes) {
        const auto v = probe(ns, p);
        prow.insert(prow.end(), v.begin(), v.end());
      }
      if (probes) probes->row(prow);
    }
    if (lumen) {
      if (solid_lumen) {
        solid_lumen->update(participant->stepped_lumen().x);
        lumen->set_fronts(participant->stepped_lumen().fronts);
      }
      const auto f = lumen->record(ns);
      if (lumen_csv) lumen_csv->row(lumen->row(f));
    }
  };
  write_fields();
  record(0.0, max_speed(ns), kinetic_energy(ns));
  next_series += series_every;

  // 4. March to time.end (or a steady state, or time.max_steps).
  long iterations_total = 0, steps = 0, capped = 0;
  int iterations_max = 0;
  double residual_max = 0, div_scaled_max = 0, dt_min = std::numeric_limits<double>::infinity(),
         dt_max = 0, step_seconds = 0;
  bool steady = false;
  long viscous_iterations = 0;
  double viscous_residual_max = 0;
  SavedState<double> exact;
  SavedState<float> rough;
  const auto save = [&] {
    if (s.steady)
      exact.save(ns.state());
    else
      rough.save(ns.state());
  };
  const auto restore = [&] {
    if (s.steady)
      exact.restore(ns.state());
    else
      rough.restore(ns.state());
    return s.steady ? exact.time : rough.time;
  };
  const double drive_speed = [&] {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int f = 0; f < 6; ++f)
      if (!s.grid.periodic[f / 2] && s.boundaries->has(f, BcType::kPressure))
        for (int b = 0; b < s.grid.cells[tangential(f / 2)[1]]; ++b)
          for (int a = 0; a < s.grid.cells[tangential(f / 2)[0]]; ++a)
            if (s.boundaries->at(f, a, b).type == BcType::kPressure) {
              lo = std::min(lo, s.boundaries->at(f, a, b).pressure);
              hi = std::max(hi, s.boundaries->at(f, a, b).pressure);
            }
    const double rho = s.properties.density, mu = s.properties.viscosity;
    double width = std::numeric_limits<double>::infinity(), length = 0;
    for (int d = 0; d < 3; ++d) {
      if (!s.grid.periodic[d]) width = std::min(width, s.grid.upper[d] - s.grid.lower[d]);
      length = std::max(length, s.grid.upper[d] - s.grid.lower[d]);
    }
    const double f = std::hypot(s.properties.body_force[0], s.properties.body_force[1],
                                s.properties.body_force[2]);
    const double gradient = (hi > lo ? (hi - lo) / length : 0.0) + f;
    const double speed =
        std::min(std::sqrt(2 * gradient * length / rho), gradient * width * width / (8 * mu));
    // Nothing drives the flow: any step resolves it; take a hundredth of the run.
    return speed > 0 ? speed : s.safety * h_min * 100 / s.end_time;
  }();
  IbStatistics ib_stats;
  IbRunFigures figures;
  // A periodic wall's flow is averaged over the run's last period, at the middle of its axis.
  const double period = walls && walls->walls()[0].law() ? walls->walls()[0].law()->period() : 0.0;
  const double mean_flow_at = walls ? 0.5 * (s.grid.lower[walls->walls()[0].along()] +
                                             s.grid.upper[walls->walls()[0].along()])
                                    : 0.0;
  Progress progress(s.end_time, "t");
  // Coupled, the solid's word ends the run; each step stands once the next word is not a repeat.
  coupler::WindowAction word = coupled ? coupled->receive() : coupler::WindowAction::kStep;
  long coupled_points = coupled ? coupled->points() : 0;
  double coupled_wait = 0;  // s in receive(): the solid's substeps and the exchange
  // The last step's scan, of the u the next step starts from.
  std::optional<FlowScan> scan;
  while (coupled ? word != coupler::WindowAction::kFinish
                 : ns.state().time < s.end_time * (1 - 1e-12)) {
    if (s.max_steps > 0 && steps >= s.max_steps) break;
    const StepLimits lim = scan ? scan->limits : ns.limits();
    double dt = 0;
    if (s.dt) {
      dt = *s.dt;
      // Coupled explicitly, a wall whose added mass outweighs it drives the speed up window
      // by window until this limit stops it (the ureter segment: 3.7, 20.5, 38.9 cm/s).
      const bool explicit_coupling = coupling && coupling->scheme == coupler::Scheme::kExplicit;
      if (dt > lim.convective)
        throw RunError(cat(
            "time.fluid_dt: ", dt, " s exceeds the convective limit ", lim.convective,
            " s (Courant 1) at step ", ns.state().step, ", t = ", ns.state().time, " s; ",
            explicit_coupling ? "under coupling.scheme: explicit a speed that grows window by "
                                "window is the added-mass instability (the fluid the wall moves "
                                "outweighs it): use coupling.scheme: implicit"
                              : "lower fluid_dt or use auto"));
    } else {
      dt = s.safety * std::min(lim.smallest(), wall_limit);
      const double prev = ns.state().dt_prev;
      // From rest, driven by pressures or a body force: the first step resolves the speed they
      // could reach (the smaller of Bernoulli's and Poiseuille's across the narrowest width);
      // then the step grows at most 20% a step until the flow's own limit takes over.
      if (prev == 0 && !std::isfinite(dt)) dt = s.safety * h_min / drive_speed;
      // AB2 with variable steps stays accurate and stable when the step grows gently. Under
      // Crank-Nicolson each new dt sets up the Helmholtz solvers again: keep the step until
      // the limit forces it down or allows 20% more.
      if (prev > 0) dt = std::min(dt, 1.2 * prev);
      if (prev > 0 && ns.crank_nicolson() && dt >= prev && dt < 1.2 * prev) dt = prev;
    }
    if (!coupled) dt = std::min(dt, s.end_time - ns.state().time);
    save();
    const double t0 = wall_now();
    if (coupled) {
      IbStepResult r;
      do {
        r = coupled->step(dt);
        const double w0 = wall_now();
        word = coupled->receive();
        coupled_wait += wall_now() - w0;
      } while (word == coupler::WindowAction::kRepeat);
      last = r.pressure;
      ib_stats.add(r);
    } else if (walls) {
      const IbStepResult r = walls->step(dt);
      last = r.pressure;
      ib_stats.add(r);
      if (period > 0 && ns.state().time > s.end_time - period * (1 + 1e-9)) {
        const double from = std::max(ns.state().time - dt, s.end_time - period);
        figures.mean_lumen_flow +=
            walls->lumen_flow_rate(0, mean_flow_at) * (ns.state().time - from);
        figures.mean_window += ns.state().time - from;
      }
    } else {
      ns.predict(dt);
      last = ns.project();
    }
    if (ns.crank_nicolson()) {
      viscous_iterations += ns.last_viscous_solve().iterations;
      viscous_residual_max =
          std::max(viscous_residual_max, ns.last_viscous_solve().relative_residual);
    }
    const double t2 = wall_now();
    step_seconds += t2 - t0;
    ++steps;
    iterations_total += last.iterations;
    iterations_max = std::max(iterations_max, last.iterations);
    residual_max = std::max(residual_max, last.relative_residual);
    if (last.iterations >= s.step.pressure.max_iterations) ++capped;
    dt_min = std::min(dt_min, dt);
    dt_max = std::max(dt_max, dt);

    scan = ns.scan(s.velocity_bound);
    const std::string bad = scan->beyond_bound ? blow_up(ns, s.velocity_bound) : std::string();
    if (!bad.empty()) {
      const long step = ns.state().step;
      const double t = ns.state().time;
      const double good_time = restore();
      ns.apply_boundaries();
      write_fields();
      throw RunError(cat("fluid: the solution blew up at step ", step, " (t = ", t, " s): ", bad,
                         " (bound fluid.velocity_bound = ", s.velocity_bound,
                         " cm/s); fields.xdmf holds the last good step, t = ", good_time,
                         " s; lower time.fluid_dt or fluid_safety"));
    }
    last_div = scan->max_divergence;
    const double vmax = scan->max_speed;
    if (vmax > 0) div_scaled_max = std::max(div_scaled_max, last_div * h_min / vmax);
    if (s.steady) {
      const double change = max_all(exact.change(ns.state()), comm);
      if (vmax > 0 && change / vmax < *s.steady) steady = true;
    }
    const double t = ns.state().time;
    const bool end = coupled ? word == coupler::WindowAction::kFinish
                             : steady || t >= s.end_time * (1 - 1e-12) ||
                                   (s.max_steps > 0 && steps >= s.max_steps);
    if (t >= next_series - 1e-12 * dt || end) {
      record(dt, vmax, kinetic_energy(ns, scan->sum_u2));
      while (next_series <= t + 1e-12 * dt)
        next_series += series_every;
    }
    if (s.fields_every > 0 && t >= next_fields - 1e-12 * dt && !end) {
      write_fields();
      while (next_fields <= t + 1e-12 * dt)
        next_fields += s.fields_every;
    }
    if (s.checkpoint && s.checkpoint_every > 0 && t >= next_checkpoint - 1e-12 * dt && !end) {
      write_checkpoint(out / "checkpoint.h5", dec, checkpoint_fields(ns),
                       {{"time", t},
                        {"step", static_cast<double>(ns.state().step)},
                        {"dt_prev", ns.state().dt_prev}});
      while (next_checkpoint <= t + 1e-12 * dt)
        next_checkpoint += s.checkpoint_every;
    }
    if (leader) progress.update(t, ns.state().step);
    if (steady) break;
  }
  if (leader) progress.finish(ns.state().time, ns.state().step);
  write_fields();
  if (s.checkpoint)
    write_checkpoint(out / "checkpoint.h5", dec, checkpoint_fields(ns),
                     {{"time", ns.state().time},
                      {"step", static_cast<double>(ns.state().step)},
                      {"dt_prev", ns.state().dt_prev}});

  // 5. Results: the verification the scene names, the velocity, the solver, the cost.
  if (walls) {
    figures.slip = walls->max_slip();
    ib_stats.report(*walls, s, summary);
  }
  if (coupled) {
    summary.set("coupling", "ib_points", coupled_points);
    summary.set("files", "coupled", std::string("coupled.xdmf"));
    // The step's cost with the solid's share apart: the window's fluid steps (repeats
    // included) and the wait for the solid's word and points.
    summary.set("cost", "coupling_fluid_wait_s", coupled_wait);
    summary.set("cost", "coupling_fluid_steps_s", step_seconds - coupled_wait);
    summary.set("coupling", "fluid_repeats", coupled->repeats());
    summary.set("coupling", "slip_at_end", coupled->max_slip());
    if (coupling->robin > 0) summary.set("coupling", "robin_number", coupled->robin_number());
    const auto f = coupled->force_on_wall();
    summary.result("force_on_wall_x", f[0]);
    summary.result("force_on_wall_y", f[1]);
    summary.result("force_on_wall_z", f[2]);
  }
  if (lumen) lumen->report(ns, summary, leader ? out / "lumen_sections.csv" : fs::path());
  for (const auto& name : s.verifications)
    if (name == "lumen_flow")
      continue;
    else if (is_ib_verification(name))
      verify_ib(name, *walls, ns, s, figures, summary);
    else
      verify(name, ns, s, summary);
  summary.result("max_velocity", max_speed(ns));
  summary.result("kinetic_energy", kinetic_energy(ns));
  for (const auto& p : s.planes)
    summary.result("flow_rate_" + p.name, flow_rate_within(ns, p.normal, p.at, p.centre, p.radius));
  summary.result("max_divergence_scaled", div_scaled_max);
  summary.result("final_time", ns.state().time);
  if (s.steady) summary.set("results", "steady", steady);
  summary.set("steps", "fluid", ns.state().step);
  summary.set("pressure_solver", "method", solver_method_names()[static_cast<int>(s.step.method)]);
  summary.set("pressure_solver", "tolerance", s.step.pressure.tolerance);
  summary.set("pressure_solver", "relax_sweeps", static_cast<long>(s.step.pressure.relax_sweeps));
  summary.set("pressure_solver", "iterations_mean",
              steps > 0 ? static_cast<double>(iterations_total) / steps : 0.0);
  summary.set("pressure_solver", "iterations_max", static_cast<long>(iterations_max));
  summary.set("pressure_solver", "relative_residual_max", residual_max);
  summary.set("pressure_solver", "solves_at_iteration_cap", capped);
  summary.set("viscous", "scheme",
              std::string(s.step.crank_nicolson ? "crank_nicolson" : "explicit"));
  if (s.step.crank_nicolson) {
    summary.set("viscous", "tolerance", s.step.viscous.tolerance);
    // Per step, over the three components' Helmholtz solves.
    summary.set("viscous", "iterations_mean",
                steps > 0 ? static_cast<double>(viscous_iterations) / steps : 0.0);
    summary.set("viscous", "relative_residual_max", viscous_residual_max);
  }
  const StepLimits lim = ns.limits();
  summary.set("time_step", "fluid_dt_min", steps > 0 ? dt_min : 0.0);
  summary.set("time_step", "fluid_dt_max", dt_max);
  summary.set("time_step", "convective_limit_at_end", lim.convective);
  summary.set("time_step", "viscous_limit", lim.viscous);
  summary.set("cost", "seconds_per_step", steps > 0 ? step_seconds / steps : 0.0);
  for (const char* part : {"predict", "viscous_solve", "pressure_solve", "correct"})
    summary.set("cost", cat(part, "_seconds_per_step"),
                steps > 0 ? ns.timers().total(part) / steps : 0.0);
  if (walls)
    summary.set("cost", "ib_transfer_seconds_per_step",
                steps > 0 ? walls->timers().total("ib_transfer") / steps : 0.0);
  // ns per cell and step, per rank: the step without the pressure solve, and the solve alone.
  const double cell_steps = steps > 0 ? steps * static_cast<double>(dec.active_cells()) / size : 1;
  summary.set("cost", "ns_per_cell_step_without_pressure",
              1e9 * (step_seconds - ns.timers().total("pressure_solve")) / cell_steps);
  summary.set("cost", "ns_per_cell_step_pressure",
              1e9 * ns.timers().total("pressure_solve") / cell_steps);
  summary.set("cost", "ns_per_cell_step", 1e9 * step_seconds / cell_steps);
  summary.set("cost", "setup_seconds", setup_seconds);
  summary.set("files", "fields", std::string("fields.xdmf"));
  summary.set("files", "series", std::string("series.csv"));
  if (!s.probes.empty()) summary.set("files", "probes", std::string("probes.csv"));
  if (s.checkpoint) summary.set("files", "checkpoint", std::string("checkpoint.h5"));
  return 0;
}

/// After a failure on some rank: if every rank of `comm` failed too (the usual case: the same
/// scene, the same collective checks), they all reach this barrier and exit in order; a rank
/// that failed alone aborts the job after a few seconds rather than leave the others waiting.
bool all_failed(MPI_Comm comm, double seconds) {
  MPI_Request req;
  MPI_Ibarrier(comm, &req);
  const double t0 = wall_now();
  int done = 0;
  while (!done && wall_now() - t0 < seconds)
    MPI_Test(&req, &done, MPI_STATUS_IGNORE);
  return done != 0;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  HYPRE_Init();
  MPI_Comm comm = MPI_COMM_NULL, errors = MPI_COMM_NULL;
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  set_log_prefix("[fluid] ");
  Summary summary("unknown");
  fs::path out;
  const double t0 = wall_now();
  int status = 0;
  CommandLine args;
  std::optional<coupler::Partner> partner;
  try {
    // Until the ranks are known every rank fails alike (the command line, the scene, the
    // partner's handshake), so none waits on another.
    args = parse_command_line("fluid", argc, argv);
    out = out_dir(args, nullptr);
    // A scene with a solid: block is one side of the coupled run, launched with its partner.
    if (const Scene scene = Scene::load(args.scene, args.overrides);
        scene.root().optional_child("solid")) {
      coupler::watch_partner(coupler::Role::kFluid);
      partner.emplace(coupler::Role::kFluid, scene.hash());
    }
    MPI_Comm_dup(partner ? partner->local() : MPI_COMM_WORLD, &comm);
    MPI_Comm_dup(comm, &errors);
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &size);
    set_log_prefix(size > 1 ? cat("[fluid ", rank, "] ") : "[fluid] ");
    status = run(args, comm, summary, out, partner ? &*partner : nullptr);
    summary.set_ok();
  } catch (const InputError& e) {
    summary.set_failed(e.what());
    status = 2;
  } catch (const RunError& e) {
    summary.set_failed(e.what());
    status = 3;
  } catch (const std::exception& e) {
    summary.set_failed(e.what());
    status = 1;
  }
  const bool together = status == 0 || errors == MPI_COMM_NULL || all_failed(errors, 10.0);
  summary.set_wall_seconds(wall_now() - t0);
  summary.set("peak_memory_mb", "fluid", peak_memory_mb());
  if (status != 0 && (rank == 0 || !together))
    std::fprintf(stderr, "fluid: error: %s\n", summary.yaml()["error"].as<std::string>().c_str());
  const char* name = partner ? "summary.fluid.yaml" : "summary.yaml";
  if (!out.empty() && (rank == 0 || !together)) {
    std::error_code ec;
    fs::create_directories(out, ec);
    summary.write(out / name);
  }
  // Coupled: a failure leaves the solid in an exchange, so the job ends (its handler names us);
  // at a clean end the leader merges both sides' summaries once the solid's is written.
  if (status != 0 && partner) coupler::abort_job(status);
  if (!together) MPI_Abort(MPI_COMM_WORLD, status);
  if (partner) {
    MPI_Barrier(partner->inter());
    if (rank == 0 && !out.empty()) {
      merge_xdmf({out / "fields.xdmf", out / "solid_fields.xdmf", out / "solid_ib_points.xdmf"},
                 out / "coupled.xdmf");
      merge_summaries(out / "summary.fluid.yaml", out / "summary.solid.yaml", out / "summary.yaml");
    }
  }
  if (errors != MPI_COMM_NULL) MPI_Comm_free(&errors);
  if (comm != MPI_COMM_NULL) MPI_Comm_free(&comm);
  partner.reset();
  HYPRE_Finalize();
  MPI_Finalize();
  return status;
}
