#include "fluid/fluid_setup.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "common/error.hpp"
#include "fluid/effects/registry.hpp"
#include "fluid/ib_verification.hpp"
#include "fluid/solid_lumen.hpp"
#include "fluid/verification.hpp"
#include "fluid/wall_blocks.hpp"

namespace urosim::fluid {

namespace {

// fluid.grid.blocks: {size: [bx, by, bz], active: [[i, j, k], ...]}, {size: [...], inside:
// {lower: [x, y, z], upper: [x, y, z]}, margin: d} (the blocks whose cells meet the box grown by
// the margin) or {size: [...], around_walls: true, margin: d} (derived from the walls once they
// are read).
BlockSpec read_blocks(const Node& n, const Grid& g) {
  BlockSpec b;
  const auto size = n.quantities("size", Dim::none, 3);
  std::array<int, 3> count{};
  for (int d = 0; d < 3; ++d) {
    b.size[d] = static_cast<int>(size[d]);
    UROSIM_CHECK(b.size[d] >= 1 && b.size[d] == size[d], n.path_of("size"),
                 ": block sizes are whole cell counts >= 1");
    count[d] = (g.cells[d] + b.size[d] - 1) / b.size[d];
  }
  if (n.has("active")) {
    const YAML::Node list = n.raw()["active"];
    UROSIM_CHECK(list.IsSequence(), n.path_of("active"),
                 ": expected a list of [i, j, k] block indices");
    for (std::size_t i = 0; i < list.size(); ++i) {
      YAML::Node wrap;
      wrap["b"] = list[i];
      const auto idx = Node(wrap, cat(n.path_of("active"), ".", i)).quantities("b", Dim::none, 3);
      b.active.push_back(
          {static_cast<int>(idx[0]), static_cast<int>(idx[1]), static_cast<int>(idx[2])});
    }
  } else if (n.has("around_walls")) {
    UROSIM_CHECK(n.flag("around_walls", false), n.path_of("around_walls"),
                 ": true or absent (give `active` or `inside` instead)");
    b.around_walls = true;
    b.margin = n.quantity("margin", Dim::length, 0.0);
    UROSIM_CHECK(b.margin >= 0, n.path_of("margin"), ": must be >= 0 cm");
  } else if (auto inside = n.optional_child("inside")) {
    const auto lo = inside->quantities("lower", Dim::length, 3);
    const auto hi = inside->quantities("upper", Dim::length, 3);
    const double margin = n.quantity("margin", Dim::length, 0.0);
    UROSIM_CHECK(margin >= 0, n.path_of("margin"), ": must be >= 0 cm");
    inside->done();
    for (int k = 0; k < count[2]; ++k)
      for (int j = 0; j < count[1]; ++j)
        for (int i = 0; i < count[0]; ++i) {
          const std::array<int, 3> idx{i, j, k};
          bool meets = true;
          for (int d = 0; d < 3; ++d) {
            const double a = g.face(d, idx[d] * b.size[d]);
            const double z = g.face(d, std::min(g.cells[d], (idx[d] + 1) * b.size[d]));
            meets = meets && z > lo[d] - margin && a < hi[d] + margin;
          }
          if (meets) b.active.push_back(idx);
        }
  } else {
    throw InputError(cat(n.path(),
                         ": give the blocks kept, `active: [[i, j, k], ...]`, a box "
                         "they meet, `inside: {lower: [...], upper: [...]}`, or "
                         "`around_walls: true`"));
  }
  n.done();
  return b;
}

void read_grid(const Node& n, Grid& g) {
  const YAML::Node cells = n.raw()["cells"];
  UROSIM_CHECK(n.has("cells") && cells.IsSequence() && cells.size() == 3, n.path_of("cells"),
               ": expected 3 cell counts [nx, ny, nz]");
  for (int d = 0; d < 3; ++d) {
    YAML::Node wrap;
    wrap["n"] = cells[d];
    g.cells[d] = static_cast<int>(Node(wrap, cat(n.path_of("cells"), ".", d)).integer("n"));
    UROSIM_CHECK(g.cells[d] >= 1, n.path_of("cells"), ": ", g.cells[d], " cells in ", "xyz"[d],
                 "; each direction needs at least 1");
  }
  const auto lo = n.quantities("lower", Dim::length, 3), hi = n.quantities("upper", Dim::length, 3);
  for (int d = 0; d < 3; ++d) {
    g.lower[d] = lo[d];
    g.upper[d] = hi[d];
    UROSIM_CHECK(hi[d] > lo[d], n.path_of("upper"), ": ", "xyz"[d], " = ", hi[d],
                 " cm must exceed the lower corner's ", lo[d], " cm");
  }
}

std::array<double, 3> three(const std::vector<double>& v) {
  return {v[0], v[1], v[2]};
}

// fluid.immersed_boundary (the forcing loop's options) and fluid.effects (the walls it holds).
// `loaded`: a boundary region puts a pressure on a lumen's opening, so the walls carry the
// pressure difference between the lumen and the fluid around it.
void read_immersed_boundary(const Node& fluid, FluidSetup& s, const std::filesystem::path& base_dir,
                            bool loaded, bool coupled) {
  const std::optional<Node> ib = fluid.optional_child("immersed_boundary");
  const std::vector<Node> effects = fluid.list("effects");
  if (!ib && effects.empty() && !coupled) return;
  UROSIM_CHECK(!effects.empty() || coupled, fluid.path_of("immersed_boundary"),
               ": no wall to hold; name one under fluid.effects (rigid_wall, prescribed_wall)");
  // The coupled wall is the solid's lumen; a fluid wall beside it would share its forcing.
  UROSIM_CHECK(effects.empty() || !coupled, fluid.path_of("effects"),
               ": a coupled scene's wall is the solid's (solid:); fluid walls are for scenes "
               "without one");
  IbOptions o;
  std::string method = "auto";
  if (ib) {
    o.kernel = delta_kernel(ib->choice("kernel", delta_kernel_names(), "peskin_4"));
    o.tolerance = ib->quantity("tolerance", Dim::none, o.tolerance);
    UROSIM_CHECK(o.tolerance > 0 && o.tolerance < 1, ib->path_of("tolerance"), ": ", o.tolerance,
                 " must lie in (0, 1) (the slip at the points over the flow's speed)");
    o.max_iterations = static_cast<int>(ib->integer("max_iterations", o.max_iterations));
    UROSIM_CHECK(o.max_iterations >= 1, ib->path_of("max_iterations"), ": must be >= 1");
    method = ib->choice("method", {"auto", "multi_direct", "conjugate_gradient"}, "auto");
    o.single_pass =
        ib->choice("inner_solve", {"converged", "single_pass"}, "converged") == "single_pass";
    UROSIM_CHECK(!o.single_pass || method != "conjugate_gradient", ib->path_of("inner_solve"),
                 ": single_pass is the multi_direct loop's variant; conjugate_gradient needs ",
                 "every inner solve converged (its operator must be linear)");
    o.half_distribution = ib->choice("distribution", {"full", "half"}, "full") == "half";
    UROSIM_CHECK(
        !o.half_distribution || method != "conjugate_gradient", ib->path_of("distribution"),
        ": half spreads each point's force to its wall's side only, so spreading is no ",
        "longer interpolation's adjoint, which conjugate_gradient needs; use multi_direct");
    // A coupled wall's points stay on the solid's surface by default: retracted, they hold the
    // pressure over a larger surface (the coupled tube at 0.4 h: its volume change 6.5% above
    // the solid alone's, 3.0% at 0; the volume entered off the lumen's by 8.0%, 1.7% at 0).
    s.retraction = ib->quantity("retraction", Dim::none,
                                coupled               ? 0.0
                                : o.half_distribution ? kHalfDistributionRetraction
                                                      : kDefaultRetraction);
    UROSIM_CHECK(s.retraction >= 0 && s.retraction <= 1, ib->path_of("retraction"), ": ",
                 s.retraction, " must lie in [0, 1] (a share of the smallest cell size)");
    ib->done();
  } else {
    s.retraction = coupled ? 0.0 : kDefaultRetraction;
  }
  const double h = std::min({s.grid.h(0), s.grid.h(1), s.grid.h(2)});
  for (const Node& item : effects) {
    const auto [name, node] = item.single_entry();
    s.walls.push_back(make_wall_effect(name, node, s.grid, s.retraction * h, base_dir));
  }
  // auto: the CG where the walls' normal slip is what the loop is slow to remove (it takes
  // about 1% an iteration): a wall that moves, or one that holds a pressure difference (the IB
  // tube with 1 Ba on its lumen's opening: the loop at its cap of 100 with 66% slip; the CG 18
  // iterations, README).
  bool normal_load = loaded || coupled;  // the solid's wall moves
  for (const Wall& w : s.walls)
    normal_load = normal_load || w.moves();
  o.method = method == "auto" ? (normal_load && !o.single_pass && !o.half_distribution
                                     ? IbMethod::kConjugateGradient
                                     : IbMethod::kMultiDirect)
                              : ib_method(method);
  s.ib = o;
}

// The fluid confirms it holds every point of the solid's at t_0 (the router would find out at
// the first exchange, in the middle of the run).
void check_holds(const FluidSetup& s, const coupler::LumenOutline& lumen) {
  const Grid& g = s.grid;
  std::vector<char> active;
  std::array<int, 3> count{};
  if (s.blocks) {
    for (int d = 0; d < 3; ++d)
      count[d] = (g.cells[d] + s.blocks->size[d] - 1) / s.blocks->size[d];
    active.assign(static_cast<std::size_t>(count[0]) * count[1] * count[2], 0);
    for (const auto& b : s.blocks->active)
      active[(static_cast<std::size_t>(b[2]) * count[1] + b[1]) * count[0] + b[0]] = 1;
  }
  for (std::size_t p = 0; 3 * p < lumen.points.size(); ++p) {
    const double* x = &lumen.points[3 * p];
    std::array<int, 3> c{};
    for (int d = 0; d < 3; ++d) {
      UROSIM_CHECK(g.periodic[d] || (x[d] >= g.lower[d] && x[d] <= g.upper[d]), "fluid.grid: the ",
                   "solid's IB point ", p, " at (", x[0], ", ", x[1], ", ", x[2],
                   ") cm lies outside ", "the box (", "xyz"[d], " from ", g.lower[d], " to ",
                   g.upper[d], " cm); the box must hold the solid's lumen");
      c[d] =
          std::clamp(static_cast<int>(std::floor((x[d] - g.lower[d]) / g.h(d))), 0, g.cells[d] - 1);
    }
    if (!s.blocks) continue;
    const std::array<int, 3> b{c[0] / s.blocks->size[0], c[1] / s.blocks->size[1],
                               c[2] / s.blocks->size[2]};
    UROSIM_CHECK(active[(static_cast<std::size_t>(b[2]) * count[1] + b[1]) * count[0] + b[0]],
                 "fluid.grid.blocks: the solid's IB point ", p, " at (", x[0], ", ", x[1], ", ",
                 x[2], ") cm lies in the removed block [", b[0], ", ", b[1], ", ", b[2],
                 "]; keep it (around_walls: true keeps every block the lumen's kernels reach)");
  }
}

}  // namespace

FluidSetup read_fluid_setup(const Node& root, int ranks, const std::filesystem::path& base_dir,
                            const SolidWallQuery& solid_wall) {
  FluidSetup s;
  const Node fluid = root.child("fluid");
  // Ranks: a count or a process grid [px, py, pz] (0 entries free).
  s.ranks = ranks;
  if (fluid.has("ranks")) {
    const YAML::Node r = fluid.raw()["ranks"];
    if (r.IsSequence()) {
      const auto dims = fluid.quantities("ranks", Dim::none, 3);
      long product = 1;
      for (int d = 0; d < 3; ++d) {
        s.dims[d] = static_cast<int>(dims[d]);
        UROSIM_CHECK(s.dims[d] >= 0 && s.dims[d] == dims[d], fluid.path_of("ranks"),
                     ": process grid entries are whole numbers >= 0 (0: free)");
        if (s.dims[d] > 0) product *= s.dims[d];
      }
      UROSIM_CHECK(ranks % product == 0, fluid.path_of("ranks"), ": a process grid of ", s.dims[0],
                   " x ", s.dims[1], " x ", s.dims[2], " does not fit the ", ranks,
                   " ranks launched");
    } else {
      const long n = fluid.integer("ranks");
      UROSIM_CHECK(n >= 1, fluid.path_of("ranks"), ": ", n, " must be >= 1");
      // The launcher may override the scene's count (run --np-fluid): the launched size wins.
    }
  }
  s.properties.density = fluid.quantity("density", Dim::density);
  s.properties.viscosity = fluid.quantity("viscosity", Dim::viscosity);
  UROSIM_CHECK(s.properties.density > 0, fluid.path_of("density"), ": ", s.properties.density,
               " g/cm3 must be > 0");
  UROSIM_CHECK(s.properties.viscosity > 0, fluid.path_of("viscosity"), ": ", s.properties.viscosity,
               " P must be > 0 (a dynamic viscosity; urine at 37 C: about 0.007 P)");
  if (fluid.has("body_force"))
    s.properties.body_force = three(fluid.quantities("body_force", Dim::none, 3));
  const Node grid = fluid.child("grid");
  read_grid(grid, s.grid);
  if (auto blocks = grid.optional_child("blocks")) s.blocks = read_blocks(*blocks, s.grid);
  grid.done();
  auto boundaries = read_boundary_entries(fluid.child("boundaries"), s.grid);
  // The faster by measurement: PFMG on a whole box, BoomerAMG on a reduced domain's many boxes
  // (the ureter at Domain 1, 854 blocks: 0.17 s a solve against PFMG's 2 s, README).
  const std::string default_solver = s.blocks ? "boomeramg_pcg" : "pfmg_pcg";
  s.step.method = solver_method(default_solver);
  if (auto ps = fluid.optional_child("pressure_solver")) {
    s.step.method = solver_method(ps->choice("method", solver_method_names(), default_solver));
    s.step.pressure.tolerance = ps->quantity("tolerance", Dim::none, 1e-8);
    s.step.pressure.max_iterations = static_cast<int>(ps->integer("max_iterations", 200));
    UROSIM_CHECK(s.step.pressure.tolerance > 0 && s.step.pressure.tolerance < 1,
                 ps->path_of("tolerance"), ": ", s.step.pressure.tolerance, " must lie in (0, 1)");
    UROSIM_CHECK(s.step.pressure.max_iterations > 0, ps->path_of("max_iterations"),
                 ": must be > 0");
    s.step.pressure.relax_sweeps = static_cast<int>(ps->integer("relax_sweeps", 1));
    UROSIM_CHECK(s.step.pressure.relax_sweeps >= 1 && s.step.pressure.relax_sweeps <= 8,
                 ps->path_of("relax_sweeps"), ": ", s.step.pressure.relax_sweeps,
                 " must lie in 1..8 (PFMG's sweeps before and after each coarse correction)");
    ps->done();
  } else {
    s.step.pressure.tolerance = 1e-8;
  }
  s.step.crank_nicolson =
      fluid.choice("viscous", {"explicit", "crank_nicolson"}, "explicit") == "crank_nicolson";
  s.step.viscous = s.step.pressure;
  if (auto vs = fluid.optional_child("viscous_solver")) {
    UROSIM_CHECK(s.step.crank_nicolson, vs->path(),
                 ": only with fluid.viscous: crank_nicolson (the explicit step solves nothing)");
    s.step.viscous.tolerance = vs->quantity("tolerance", Dim::none, s.step.pressure.tolerance);
    s.step.viscous.max_iterations =
        static_cast<int>(vs->integer("max_iterations", s.step.pressure.max_iterations));
    UROSIM_CHECK(s.step.viscous.tolerance > 0 && s.step.viscous.tolerance < 1,
                 vs->path_of("tolerance"), ": ", s.step.viscous.tolerance, " must lie in (0, 1)");
    UROSIM_CHECK(s.step.viscous.max_iterations > 0, vs->path_of("max_iterations"), ": must be > 0");
    vs->done();
  }
  bool lumen_regions = false;
  for (const auto& face : boundaries)
    for (const auto& e : face)
      lumen_regions = lumen_regions || e.region.shape == Region::Shape::kLumen;
  s.coupled = root.optional_child("solid").has_value();
  read_immersed_boundary(fluid, s, base_dir, lumen_regions, s.coupled);
  std::vector<std::function<bool(const std::array<double, 3>&)>> lumens;
  for (const Wall& w : s.walls)
    if (!w.moves())
      lumens.push_back([shape = w.shape()](const std::array<double, 3>& x) {
        return geometry::in_lumen(shape, x);
      });
  const double h_min = std::min({s.grid.h(0), s.grid.h(1), s.grid.h(2)});
  if (s.coupled && solid_wall) {
    // The lumen diagnostics measure the solid's lumen as it moves: it comes every window.
    const auto named =
        root.has("diagnostics") ? root.texts("diagnostics") : std::vector<std::string>{};
    const bool measures = std::find(named.begin(), named.end(), "lumen_flow") != named.end();
    s.solid_lumen =
        solid_wall({{s.grid.h(0), s.grid.h(1), s.grid.h(2)}, s.retraction * h_min, measures});
    // An end ring on a face, or tilted against it by a few degrees, lies within two cells of it.
    const double reach = 2 * std::max({s.grid.h(0), s.grid.h(1), s.grid.h(2)});
    for (int ring : {0, s.solid_lumen->rings - 1})
      lumens.push_back(lumen_opening(*s.solid_lumen, ring, reach));
  }
  resolve_lumen_regions(boundaries, s.grid, lumens);
  s.boundaries = std::make_unique<BoundaryConditions>(s.grid, std::move(boundaries));
  if (s.blocks && s.blocks->around_walls) {
    UROSIM_CHECK(s.ib, grid.path_of("blocks"),
                 ": around_walls needs a wall under fluid.effects or a coupled solid");
    const int support = delta_ghosts(s.ib->kernel) + 1;
    s.blocks->active =
        s.solid_lumen
            ? blocks_around_lumen(s.grid, s.blocks->size, *s.solid_lumen, support, s.blocks->margin)
            : blocks_around_walls(s.grid, s.blocks->size, s.walls, support, s.blocks->margin);
  }
  if (s.solid_lumen) check_holds(s, *s.solid_lumen);
  if (auto init = fluid.optional_child("initial")) {
    if (init->has("velocity")) {
      s.initial.kind = InitialCondition::Kind::kUniform;
      s.initial.velocity = three(init->quantities("velocity", Dim::velocity, 3));
    } else if (auto tg = init->optional_child("taylor_green")) {
      s.initial.kind = InitialCondition::Kind::kTaylorGreen;
      s.initial.amplitude = tg->quantity("amplitude", Dim::velocity);
      for (int d = 0; d < 2; ++d)
        UROSIM_CHECK(s.grid.periodic[d], init->path_of("taylor_green"),
                     ": the vortex needs x and y periodic (fluid.boundaries)");
      const double lx = s.grid.upper[0] - s.grid.lower[0], ly = s.grid.upper[1] - s.grid.lower[1];
      UROSIM_CHECK(std::abs(lx - ly) <= 1e-12 * lx, init->path_of("taylor_green"),
                   ": the box must be square in (x, y) (one period 2 pi / k), got ", lx, " x ", ly,
                   " cm");
      tg->done();
    }
    init->done();
  }
  s.velocity_bound = fluid.quantity("velocity_bound", Dim::velocity, 1e4);
  for (const Node& p : fluid.list("flow_rates")) {
    FlowPlane plane;
    plane.name = p.text("name");
    plane.normal = static_cast<int>(p.choice("normal", {"x", "y", "z"})[0] - 'x');
    plane.at = p.quantity("at", Dim::length);
    UROSIM_CHECK(plane.at >= s.grid.lower[plane.normal] && plane.at <= s.grid.upper[plane.normal],
                 p.path_of("at"), ": ", plane.at, " cm lies outside the box (",
                 s.grid.lower[plane.normal], " to ", s.grid.upper[plane.normal], " cm)");
    if (auto w = p.optional_child("within")) {
      plane.centre = three(w->quantities("centre", Dim::length, 3));
      plane.radius = w->quantity("radius", Dim::length);
      UROSIM_CHECK(plane.radius > 0, w->path_of("radius"), ": ", plane.radius, " cm must be > 0");
      w->done();
    }
    s.planes.push_back(plane);
    p.done();
  }
  if (auto cp = fluid.optional_child("checkpoint")) {
    s.checkpoint = true;
    s.checkpoint_every = cp->quantity("every", Dim::time, 0.0);
    if (cp->has("restart")) s.restart = cp->text("restart");
    cp->done();
  }
  fluid.done();

  const Node time = root.child("time");
  s.dt = time.quantity_or_word("fluid_dt", Dim::time, "auto", std::nullopt);
  UROSIM_CHECK(!s.dt || *s.dt > 0, time.path_of("fluid_dt"), ": must be > 0 s or auto");
  s.safety = time.quantity("fluid_safety", Dim::none, 0.5);
  UROSIM_CHECK(s.safety > 0 && s.safety <= 1, time.path_of("fluid_safety"), ": ", s.safety,
               " must lie in (0, 1]");
  s.end_time = time.quantity("end", Dim::time);
  UROSIM_CHECK(s.end_time > 0, time.path_of("end"), ": must be > 0 s");
  s.max_steps = time.integer("max_steps", 0);
  if (time.has("steady_tolerance")) s.steady = time.quantity("steady_tolerance", Dim::none);
  time.has("solid_dt");
  time.has("safety");
  time.done();

  if (auto out = root.optional_child("output")) {
    s.fields_every = out->quantity("fields_every", Dim::time, 0.0);
    s.series_every = out->quantity("series_every", Dim::time, 0.0);
    for (const Node& p : out->list("probes")) {
      Probe probe;
      probe.name = p.text("name");
      probe.at = three(p.quantities("at", Dim::length, 3));
      for (int d = 0; d < 3; ++d)
        UROSIM_CHECK(probe.at[d] >= s.grid.lower[d] && probe.at[d] <= s.grid.upper[d],
                     p.path_of("at"), ": ", "xyz"[d], " = ", probe.at[d],
                     " cm lies outside the fluid box");
      s.probes.push_back(probe);
      p.done();
    }
    out->has("dir");
  }
  const std::vector<std::string> named =
      root.has("diagnostics") ? root.texts("diagnostics") : std::vector<std::string>{};
  for (const std::string& name : named) {
    const bool lumen = name == "lumen_flow";
    UROSIM_CHECK(is_verification(name) || is_ib_verification(name) || lumen, "diagnostics: '", name,
                 "' is not a fluid diagnostic; accepted: ", verification_names(), ", ",
                 ib_verification_names(), ", lumen_flow");
    UROSIM_CHECK(!(is_ib_verification(name) || lumen) || s.ib, "diagnostics: ", name,
                 " needs a wall under fluid.effects");
    s.verifications.push_back(name);
  }
  return s;
}

}  // namespace urosim::fluid
