/// urosim solid: the explicit finite-element wall (thesis 2.3), alone or as one side of the
/// coupled run.
///
/// Sample runs:
///   ./run configs/thick_tube_linear.yaml
///   ./run configs/thick_tube_linear.yaml --set solid.effects.0.fixed_nodes.components=xy
///   build/solid/solid configs/single_element_uniaxial.yaml --out out/uniaxial
#include <mpi.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <span>

#include "common/cli.hpp"
#include "common/error.hpp"
#include "common/field_writer.hpp"
#include "common/log.hpp"
#include "common/scene.hpp"
#include "common/summary.hpp"
#include "coupler/coupling_options.hpp"
#include "coupler/partner_watch.hpp"
#include "coupler/solid_participant.hpp"
#include "solid/coupled_march.hpp"
#include "solid/effects/contraction.hpp"
#include "solid/effects/fluid_load.hpp"
#include "solid/effects/registry.hpp"
#include "solid/mesh_outputs.hpp"
#include "solid/solid_setup.hpp"
#include "solid/time_step_control.hpp"
#include "solid/ureter_diagnostics.hpp"
#include "solid/wall_diagnostics.hpp"
#include "solid/wall_shear_stress.hpp"

namespace fs = std::filesystem;
using namespace urosim;
using namespace urosim::solid;

namespace {

using Args = CommandLine;

std::vector<std::unique_ptr<SolidEffect>> make_effects(const Node& solid, const SolidModel& model) {
  std::vector<std::unique_ptr<SolidEffect>> effects;
  for (const Node& item : solid.list("effects")) {
    auto [name, node] = item.single_entry();
    effects.push_back(make_solid_effect(name, node, model));
  }
  return effects;
}

void write_fields(TetFieldWriter& writer, const SolidSolver& solver) {
  const WallFields f = wall_fields(solver);
  writer.write(solver.state().time, solver.state().x, {{"displacement", 3, f.displacement}},
               {{"von_mises", 1, f.von_mises},
                {"equivalent_strain", 1, f.equivalent_strain},
                {"shear_modulus", 1, f.shear_modulus}});
}

int run(const Args& args, Summary& summary, fs::path& out, const coupler::Partner* partner) {
  const double t_start = wall_now();
  // 1. The scene, with overrides, checked key by key.
  const Scene scene = Scene::load(args.scene, args.overrides);
  out = out_dir(args, &scene);
  summary = Summary(scene.name());
  const Node root = scene.root();
  root.has("scene");
  root.has("resolution");  // applied by Scene::load
  root.has("output");
  root.has("diagnostics");
  root.has("coupling");
  root.has("fluid");

  // 2. Mesh, material, time and solve settings; every element checked for inversion. The ureter
  // outputs (probes, observation node, smoothing, snapshots) are read first, from the same root,
  // so the output block's done() knows them.
  UreterOutputOptions ureter_output = read_ureter_output(root);
  std::optional<double> fluid_dt;
  std::optional<coupler::CouplingOptions> coupling;
  if (partner) {
    fluid_dt = root.child("time").quantity("fluid_dt", Dim::time);
    coupling = coupler::read_coupling(root);
  }
  SolidSetup setup = read_solid_setup(scene, root);
  root.done();
  UROSIM_CHECK(!partner || !setup.quasi_static, "solid.solve.mode: quasi_static has no time to ",
               "couple; a coupled run is dynamic");
  // A mesh with section rings samples them (rings.csv): by default every 1 ms of a dynamic run.
  if (!setup.mesh.rings.empty() && !setup.quasi_static && setup.series_every == 0)
    setup.series_every = 1e-3;
  omp_set_num_threads(setup.threads);
  fs::create_directories(out);
  {
    std::ofstream echo(out / "scene.yaml");
    echo << scene.dump() << "\n";
  }

  // 3. The discrete wall (its masses scaled first, if asked: contact sizes its penalty on them)
  // and the effects the scene names (and no others).
  const double c_mass = setup.quasi_static ? 0.0 : setup.mass_damping;
  SolidModel scaled_model(std::move(setup.mesh), std::move(setup.material));
  if (setup.mass_scaling_dt) {
    const double g =
        setup.mass_scaling_modulus
            ? *setup.mass_scaling_modulus / (2.0 * (1.0 + scaled_model.material().poisson))
            : TimeStepControl(scaled_model, std::numeric_limits<double>::infinity(), 1.0, c_mass,
                              !setup.dt)
                  .initial_modulus();
    const auto ms = scaled_model.scale_masses(*setup.mass_scaling_dt, c_mass, g);
    summary.set("mass_scaling", "dt", *setup.mass_scaling_dt);
    summary.set("mass_scaling", "elements_scaled", static_cast<long>(ms.elements));
    summary.set("mass_scaling", "added_mass_fraction", ms.added_mass_fraction);
    summary.set("mass_scaling", "max_density_factor", ms.max_density_factor);
    log_info("solid: mass scaling to ", *setup.mass_scaling_dt, " s: ", ms.elements, " elements, +",
             100 * ms.added_mass_fraction, "% mass");
  }
  const SolidModel& model = scaled_model;
  auto effects = make_effects(root.child("solid"), model);

  // 4. The stable time step (errata: P-wave speed, smallest altitude, damping included).
  double effects_limit = std::numeric_limits<double>::infinity();
  for (const auto& e : effects)
    effects_limit = std::min(effects_limit, e->stable_time_step());
  const double limit = std::min(model.stable_time_step(c_mass), effects_limit);
  const TimeStepControl step_control(model, effects_limit, setup.safety, c_mass,
                                     !setup.quasi_static && !setup.dt);
  UROSIM_CHECK(!partner || !step_control.adaptive(), "solid.material: a modulus table's adaptive ",
               "step does not fit the coupling's fixed substeps; give time.solid_dt");
  // Coupled: the window of fluid_dt in N whole substeps at or below the stable step.
  std::optional<coupler::CouplingClock> clock;
  if (partner)
    clock.emplace(*fluid_dt, setup.dt.value_or(setup.safety * limit), coupling->substeps);
  const double dt = clock ? clock->solid_dt()
                          : setup.dt.value_or(step_control.adaptive() ? step_control.initial()
                                                                      : setup.safety * limit);
  UROSIM_CHECK(step_control.adaptive() || dt <= limit, "time.solid_dt: ", dt,
               " s is above the stable limit ", limit,
               " s of this mesh and material (smallest altitude ", model.min_altitude(),
               " cm); use solid_dt <= ", limit, " s or auto");
  summary.set("time_step", "solid_dt", dt);
  summary.set("time_step", "stable_limit", limit);
  summary.set("resolution", "solid_elements", static_cast<long>(model.num_tets()));
  summary.set("resolution", "solid_nodes", static_cast<long>(model.num_nodes()));
  summary.set("mesh", "source", setup.mesh_source);
  summary.set("mesh", "min_altitude_cm", setup.quality.min_altitude);
  summary.set("mesh", "min_dihedral_deg", setup.quality.min_dihedral_deg);
  summary.set("mesh", "max_aspect_ratio", setup.quality.max_aspect_ratio);
  summary.set("mesh", "volume_cm3", setup.quality.total_volume);
  write_mesh_outputs(out, setup, model.mesh(), summary);
  log_info("solid: ", model.num_tets(), " tets, ", model.num_nodes(), " nodes, dt ", dt,
           " s (limit ", limit, " s), ", setup.threads, " thread(s)");

  // Coupled: the fluid's grid sizes the lumen's IB points (or solid.ib_points.h), whose forces
  // the fluid load spreads to the lumen's nodes.
  std::optional<coupler::SolidParticipant> participant;
  geometry::IbPointSet points;
  std::vector<int> lumen_nodes;
  std::optional<LumenPoints> lumen;
  std::optional<WallShearStress> shear;  // coupled: from the fluid's forces at the points
  FluidLoad* fluid_load = nullptr;
  std::vector<const Contraction*> contractions;
  if (partner) {
    participant.emplace(*partner, *coupling, *clock);
    const coupler::WallRequest request = participant->connect();
    const auto& h = request.spacing;
    points =
        lumen_ib_points(model.mesh(), setup.ib_points_h.value_or(std::min({h[0], h[1], h[2]})));
    const LumenGrid grid = lumen_grid(model.mesh());
    lumen_nodes = grid.node;
    lumen.emplace(points, lumen_nodes, grid.columns, model.mesh().x, request.wall_offset);
    auto load = std::make_unique<FluidLoad>(points, lumen_nodes, participant->history());
    fluid_load = load.get();
    effects.push_back(std::move(load));
    std::vector<double> arc;
    std::vector<std::array<double, 3>> tangent;
    for (const auto& r : model.mesh().rings) {
      arc.push_back(r.arc_length);
      tangent.push_back(r.tangent);
    }
    // The fluid's lumen diagnostics split the reflux by the contractions' fronts.
    std::vector<std::string> names;
    for (const auto& e : effects)
      if (const auto* c = dynamic_cast<const Contraction*>(e.get())) {
        contractions.push_back(c);
        names.push_back(c->name().empty() ? cat("contraction", contractions.size()) : c->name());
      }
    participant->initialize(points.id, points.area, lumen->positions(model.mesh().x),
                            {grid.rings, grid.columns, grid.x, {}, arc, names});
    shear.emplace(points, lumen_nodes, grid.columns, std::move(arc), std::move(tangent));
    summary.set("resolution", "ib_points", points.size());
    log_info("solid: coupled, ", points.size(), " IB points, ", clock->substeps(), " substeps of ",
             dt, " s a fluid step of ", clock->fluid_dt(), " s");
  }

  SolidSolver solver(model, std::move(effects), dt);
  solver.set_mass_damping(c_mass);
  if (partner && coupling->robin > 0)
    participant->set_point_masses(
        point_masses(points, lumen_nodes, model.mass(), solver.free_dofs()));

  // 5. Output: fields (HDF5 + XDMF), the time series (CSV), the ureter's rings and probes.
  std::vector<int> tets;
  for (const auto& t : model.mesh().tets)
    tets.insert(tets.end(), t.begin(), t.end());
  // Coupled, the fluid's files take the plain names; the solid's carry its own.
  const std::string prefix = partner ? "solid_" : "";
  TetFieldWriter fields(out, prefix + "fields", model.num_nodes(), tets);
  // Coupled: the IB points where the wall puts them, at every fields output (the merged XDMF
  // shows them with the fluid's grid and the solid's mesh).
  std::unique_ptr<TetFieldWriter> ib_fields;
  if (partner)
    ib_fields = std::make_unique<TetFieldWriter>(
        out, "solid_ib_points", static_cast<std::size_t>(points.size()), std::span<const int>());
  const auto write_out = [&](const SolidSolver& s) {
    write_fields(fields, s);
    if (ib_fields)
      ib_fields->write(s.state().time, lumen->positions(s.state().x), {{"area", 1, points.area}},
                       {});
  };
  UreterDiagnostics ureter(model.mesh(), std::move(ureter_output));
  ureter.open(out);
  if (shear) shear->open(out);
  std::vector<std::string> columns({"time_s", "kinetic_energy", "external_work", "damping_work",
                                    "residual_ratio", "outer_radial_displacement_mid",
                                    "max_equivalent_strain", "shear_modulus_at_max_strain",
                                    "internal_work"});
  if (ureter.observe_node() >= 0) columns.push_back("von_mises_observe_node");
  CsvWriter series(out / (prefix + "series.csv"), columns);
  write_out(solver);
  double next_fields = setup.fields_every, next_series = 0;
  long last_fields_step = 0;
  std::size_t next_snapshot = 0;
  const auto& snapshots = ureter.options().snapshots;
  const auto record = [&](const SolidSolver& s) {
    const double t = s.state().time;
    const bool due =
        setup.series_every > 0 ? t >= next_series - 1e-12 * dt : s.state().step % 100 == 0;
    if (due) {
      const Balance& b = s.balance();
      const auto e = model.element_fields(s.state().x, s.state().v);
      const auto k = std::max_element(e.eps_eq.begin(), e.eps_eq.end()) - e.eps_eq.begin();
      // The ring history of a relaxation is fictitious: its rings are sampled at the end only.
      if (!setup.quasi_static) ureter.sample(t, s.state().x, find_contact(s), e.von_mises);
      if (shear) shear->sample(t, s.state().x, participant->last_force());
      std::vector<double> row({t, b.kinetic_energy, s.state().external_work, s.state().damping_work,
                               b.external > 0 ? b.residual / b.external : b.residual,
                               outer_radial_displacement_mid(model.mesh(), s.state().x).mean,
                               e.eps_eq[k], e.shear_modulus[k], s.state().internal_work});
      if (ureter.observe_node() >= 0) row.push_back(ureter.observe_von_mises());
      series.row(row);
      next_series += setup.series_every;
    }
    bool write = setup.fields_every > 0 && t >= next_fields - 1e-12 * dt;
    if (write) next_fields += setup.fields_every;
    // Snapshots (Fig 5.8): the first step at or after each time, once.
    for (; next_snapshot < snapshots.size() && t >= snapshots[next_snapshot] - 1e-12 * dt;
         ++next_snapshot)
      write = true;
    if (write && s.state().step != last_fields_step) {
      write_out(s);
      last_fields_step = s.state().step;
    }
  };

  // 6. March: dynamic relaxation to equilibrium, or the dynamic run to time.end.
  if (setup.quasi_static) {
    if (setup.end_time > 0)
      setup.relaxation.max_steps =
          std::min(setup.relaxation.max_steps, static_cast<long>(std::ceil(setup.end_time / dt)));
    // Progress of a relaxation is the decades of out-of-balance force removed, out of those the
    // tolerance asks for.
    const double decades = -std::log10(setup.relaxation.force_tolerance);
    const auto fraction = [&](const SolidSolver& s) {
      const Balance& b = s.balance();
      const double ratio = b.external > 0 ? b.residual / b.external : 1.0;
      return std::clamp(-std::log10(std::max(ratio, 1e-300)) / decades, 0.0, 1.0);
    };
    Progress progress(1.0, "relaxation, residual decades");
    const RelaxationResult r = relax(solver, setup.relaxation, [&](const SolidSolver& s) {
      record(s);
      progress.update(fraction(s), s.state().step);
    });
    progress.finish(fraction(solver), solver.state().step);
    summary.set("solve", "mode", std::string("quasi_static"));
    summary.set("solve", "converged", r.converged);
    summary.set("solve", "steps", r.steps);
    summary.set("solve", "residual_ratio", r.residual_ratio);
    summary.set("solve", "lowest_mode_rad_per_s", r.omega);
    summary.set("solve", "fictitious_dt_min", r.min_dt);
    summary.set("solve", "fictitious_dt_max", r.max_dt);
    if (r.stagnated)
      throw RunError(cat(
          "solid: dynamic relaxation stagnated after ", r.steps, " steps at an out-of-balance of ",
          r.residual_ratio, " of the external force, above solid.solve.force_tolerance = ",
          setup.relaxation.force_tolerance, " (round-off floor); raise force_tolerance"));
    if (!r.converged)
      throw RunError(cat("solid: dynamic relaxation did not converge in ", r.steps,
                         " steps (out-of-balance ", r.residual_ratio,
                         " of the external force); raise solid.solve.max_steps"));
  } else if (partner) {
    Progress progress(setup.end_time, "t");
    CoupledMarchFigures figures;
    // Each accepted window's fluid steps (and, implicit, the residual it ended at): where a
    // run's interface iterations go. Renamed complete at the end, as rings.csv is.
    const bool implicit = coupling->scheme == coupler::Scheme::kImplicit;
    std::vector<std::string> window_columns{"time_s", "window", "fluid_steps"};
    if (implicit) window_columns.insert(window_columns.end(), {"residual", "capped"});
    CsvWriter window_csv(out / "coupling.part.csv", window_columns);
    try {
      // What the fluid measures the lumen by: its node grid and the contractions' fronts.
      const auto lumen_state = [&](const std::vector<double>& x, double t) {
        coupler::LumenState state;
        state.x.reserve(3 * lumen_nodes.size());
        for (int n : lumen_nodes)
          state.x.insert(state.x.end(), x.begin() + 3 * n, x.begin() + 3 * n + 3);
        for (const Contraction* c : contractions)
          state.fronts.push_back(c->front(t));
        return state;
      };
      figures = march_coupled(
          solver, *fluid_load, points, *lumen, *participant, *clock, setup.end_time,
          setup.relaxation.ramp,
          [&](const SolidSolver& s) {
            record(s);
            const coupler::WindowStats& w = participant->stats();
            const double row[] = {s.state().time, static_cast<double>(w.windows - 1),
                                  static_cast<double>(w.last_iterations), w.last_residual,
                                  w.last_capped ? 1.0 : 0.0};
            window_csv.row(std::span<const double>(row, window_columns.size()));
            progress.update(s.state().time, s.state().step);
          },
          lumen_state);
    } catch (const RunError& e) {
      // The explicit scheme's known failure: a wall the fluid's added mass outweighs.
      if (coupling->scheme != coupler::Scheme::kExplicit) throw;
      throw RunError(cat(e.what(), "; under coupling.scheme: explicit this is the added-mass ",
                         "instability (the fluid the wall moves outweighs it): use ",
                         "coupling.scheme: implicit"));
    }
    progress.finish(solver.state().time, solver.state().step);
    fs::rename(out / "coupling.part.csv", out / "coupling.csv");
    summary.set("files", "coupling", std::string("coupling.csv"));
    summary.set("solve", "mode", std::string("dynamic"));
    report_coupling(*coupling, *clock, participant->stats(), figures, summary);
  } else {
    Progress progress(setup.end_time, "t");
    const double ramp = setup.relaxation.ramp;
    double min_dt = dt, max_dt = dt;
    while (solver.state().time < setup.end_time * (1 - 1e-12)) {
      solver.step(ramp > 0 ? std::min(1.0, (solver.state().time + solver.dt()) / ramp) : 1.0);
      record(solver);
      progress.update(solver.state().time, solver.state().step);
      if (step_control.adaptive()) {
        solver.set_dt(step_control.next(solver.element_stats(), solver.dt()));
        min_dt = std::min(min_dt, solver.dt());
        max_dt = std::max(max_dt, solver.dt());
      }
    }
    progress.finish(solver.state().time, solver.state().step);
    summary.set("solve", "mode", std::string("dynamic"));
    if (step_control.adaptive()) {
      summary.set("time_step", "adaptive", true);
      summary.set("time_step", "min_dt", min_dt);
      summary.set("time_step", "max_dt", max_dt);
    }
  }
  if (solver.state().step != last_fields_step) write_out(solver);

  // 7. Results: the wall, the ureter (smoothed probes, pulse metrics; files renamed complete),
  // the energy balance, the effects; effect shares, cost.
  if (setup.quasi_static) {
    const auto e = model.element_fields(solver.state().x, solver.state().v);
    ureter.sample(solver.state().time, solver.state().x, find_contact(solver), e.von_mises);
  }
  report_energy(energy_balance(solver), summary);
  ureter.finish(out, summary);
  if (shear) shear->finish(out, summary);
  for (const auto& [key, value] : wall_results(solver))
    summary.result(key, value);
  std::map<std::string, double> effect_results;
  for (const auto& e : solver.effects())
    e->results(effect_results);
  for (const auto& [key, value] : effect_results)
    summary.result(key, value);
  const double wall = wall_now() - t_start;
  summary.set("steps", "solid", solver.state().step);
  for (const auto& e : solver.effects())
    summary.set("effects", e->label(), solver.timers().total(e->label()) / wall);
  summary.set("material", "model", setup.material_model);
  summary.set("material", "table_clamped_element_steps", solver.clamped_element_steps());
  summary.set("cost", "internal_forces_s", solver.timers().total("internal_forces"));
  summary.set("cost", "ns_per_element_step",
              1e9 * solver.timers().total("internal_forces") /
                  std::max(1.0, static_cast<double>(solver.state().step) * model.num_tets()));
  summary.set("files", partner ? "solid_fields" : "fields", prefix + "fields.xdmf");
  if (partner) summary.set("files", "solid_ib_points", std::string("solid_ib_points.xdmf"));
  summary.set("files", partner ? "solid_series" : "series", prefix + "series.csv");
  if (!ureter.options().probes.empty()) summary.set_list("files", "plots", plot_probes(out));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  set_log_prefix("[solid] ");
  Summary summary("unknown");
  fs::path out;
  const double t0 = wall_now();
  int status = 0;
  Args args;
  bool mpi = false;
  std::optional<coupler::Partner> partner;
  try {
    args = parse_command_line("solid", argc, argv);
    out = out_dir(args, nullptr);
    // A scene with a fluid: block is one side of the coupled run, launched with its partner.
    if (const Scene scene = Scene::load(args.scene, args.overrides);
        scene.root().optional_child("fluid")) {
      MPI_Init(&argc, &argv);
      mpi = true;
      coupler::watch_partner(coupler::Role::kSolid);
      partner.emplace(coupler::Role::kSolid, scene.hash());
    }
    status = run(args, summary, out, partner ? &*partner : nullptr);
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
  summary.set_wall_seconds(wall_now() - t0);
  summary.set("peak_memory_mb", "solid", peak_memory_mb());
  if (status != 0)
    std::fprintf(stderr, "solid: error: %s\n", summary.yaml()["error"].as<std::string>().c_str());
  if (!out.empty()) {
    std::error_code ec;
    fs::create_directories(out, ec);
    summary.write(out / (mpi ? "summary.solid.yaml" : "summary.yaml"));
  }
  if (mpi) {
    // A failure mid-run leaves the fluid in an exchange: end the job (its handler names us). At
    // a clean end the fluid's leader merges the summaries once this one is written.
    if (status != 0 && partner) coupler::abort_job(status);
    if (partner) MPI_Barrier(partner->inter());
    partner.reset();
    MPI_Finalize();
  }
  return status;
}
