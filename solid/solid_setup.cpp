#include "solid/solid_setup.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <utility>

#include "common/error.hpp"

namespace urosim::solid {

namespace {

std::filesystem::path beside(const Scene& scene, const std::string& file) {
  const std::filesystem::path p(file);
  return p.is_absolute() ? p : scene.file().parent_path() / p;
}

/// generate: ureter (thesis 4.2.2): the section swept along the centre line.
void read_ureter(const Scene& scene, const Node& m, SolidSetup& s) {
  UreterMeshSpec u;
  u.resolution =
      m.choice("resolution", {"mesh1", "mesh2", "mesh3", "mesh4", "mesh5"}, u.resolution);
  const UreterResolution& row = ureter_resolution(u.resolution);
  u.around = static_cast<int>(m.integer("around", row.around));
  UROSIM_CHECK(u.around >= 3, m.path_of("around"), ": ", u.around,
               "; accepted: 3 or more points around each contour");
  u.layers = static_cast<int>(m.integer("layers", row.layers));
  UROSIM_CHECK(u.layers >= 2, m.path_of("layers"), ": ", u.layers,
               "; accepted: 2 or more node layers through the wall (2: lumen and outer only)");
  u.element_size = m.quantity("element_size", Dim::length, u.element_size);
  UROSIM_CHECK(u.element_size > 0, m.path_of("element_size"), ": ", u.element_size,
               " cm; accepted: > 0 cm (Table 4.1: 0.7 cm)");
  if (auto cs = m.optional_child("cross_section"))
    u.section = geometry::CrossSection::from_scene(*cs, scene.file().parent_path());

  // Required, so that no scene depends on where it lies relative to the shipped line.
  UROSIM_CHECK(m.has("centerline"), m.path_of("centerline"),
               ": required with generate: ureter; accepted: straight (with length: 6 cm, along +z) "
               "or a CSV file of x, y, z points in cm (from a scene in configs/: "
               "geometry/centerline_default.csv)");
  const std::string line = m.text("centerline");
  if (line == "straight") {
    const double length = m.quantity("length", Dim::length);
    UROSIM_CHECK(length > 0, m.path_of("length"), ": ", length, " cm; accepted: > 0 cm");
    u.centerline = geometry::Centerline::straight(length);
  } else {
    UROSIM_CHECK(!m.has("length"), m.path_of("length"),
                 ": only with centerline: straight (a file's line has its own length; use "
                 "segment: [s0, s1] to mesh part of it)");
    try {
      u.centerline = geometry::Centerline::read_csv(beside(scene, line));
    } catch (const InputError& e) {
      throw InputError(cat(m.path_of("centerline"), ": ", e.what()));
    }
  }
  const double length = u.centerline.length();
  if (m.has("segment")) {
    const auto v = m.quantities("segment", Dim::length, 2);
    UROSIM_CHECK(v[0] >= 0 && v[0] < v[1] && v[1] <= length * (1 + 1e-9), m.path_of("segment"),
                 ": [", v[0], ", ", v[1], "] cm is not an interval of the centre line ",
                 u.centerline.source(), "; accepted: [s0, s1] with 0 <= s0 < s1 <= ", length,
                 " cm");
    u.segment = std::array<double, 2>{v[0], std::min(v[1], length)};
  }
  m.done();
  // The whole line must clear the wall, also outside the segment: one message names the bend.
  try {
    u.centerline.check_bends(u.section.outer_extent());
  } catch (const InputError& e) {
    throw InputError(cat(m.path_of("centerline"), ": ", e.what()));
  }
  try {
    s.mesh = generate_ureter(u);
  } catch (const InputError& e) {
    throw InputError(cat(m.path(), ": ", e.what()));
  }
  s.mesh_source = "generated ureter";
  s.mesh_kind = "ureter";
  s.ureter = std::move(u);
}

void read_mesh(const Scene& scene, const Node& m, SolidSetup& s) {
  if (m.has("file")) {
    const auto file = beside(scene, m.text("file"));
    UROSIM_CHECK(!m.has("generate"), m.path(), ": give either 'file' or 'generate', not both");
    m.done();
    UROSIM_CHECK(std::filesystem::exists(file), m.path_of("file"), ": mesh file '", file.string(),
                 "' not found");
    s.mesh = read_gmsh(file);
    s.mesh_source = file.string();
    s.mesh_kind = "file";
    return;
  }
  const std::string kind = m.choice("generate", {"tube", "ureter"});
  if (kind == "ureter") {
    read_ureter(scene, m, s);
    return;
  }
  TubeSpec t;
  t.inner_radius = m.quantity("inner_radius", Dim::length, t.inner_radius);
  t.outer_radius = m.quantity("outer_radius", Dim::length, t.outer_radius);
  t.length = m.quantity("length", Dim::length, t.length);
  t.around = static_cast<int>(m.integer("around", t.around));
  t.through = static_cast<int>(m.integer("through", t.through));
  t.along = static_cast<int>(m.integer("along", t.along));
  m.done();
  UROSIM_CHECK(t.inner_radius > 0 && t.outer_radius > t.inner_radius, m.path(),
               ": need 0 < inner_radius < outer_radius (got ", t.inner_radius, " and ",
               t.outer_radius, " cm)");
  UROSIM_CHECK(t.length > 0, m.path_of("length"), ": must be > 0");
  UROSIM_CHECK(t.around >= 3 && t.through >= 1 && t.along >= 1, m.path(),
               ": need around >= 3, through >= 1, along >= 1");
  s.mesh = generate_tube(t);
  s.mesh_source = "generated " + kind;
  s.mesh_kind = kind;
}

void read_material(const Scene& scene, const Node& m, SolidSetup& s) {
  s.material_model =
      m.choice("model", {"linear", "equivalent_strain_table", "equivalent_strain_potential"});
  WallMaterial& w = s.material;
  w.poisson = m.quantity("poisson", Dim::none);
  UROSIM_CHECK(w.poisson > -1 && w.poisson < 0.5, m.path_of("poisson"), ": ", w.poisson,
               " is outside (-1, 0.5)");
  w.density = m.quantity("density", Dim::density);
  UROSIM_CHECK(w.density > 0, m.path_of("density"), ": must be > 0");
  // The thesis gives no wall damping (L.925, L.955): scenes state it (errata.md).
  w.damping = m.quantity("damping", Dim::viscosity);
  UROSIM_CHECK(w.damping >= 0, m.path_of("damping"), ": must be >= 0");
  if (s.material_model == "linear") {
    const double young = m.quantity("young", Dim::pressure);
    UROSIM_CHECK(young > 0, m.path_of("young"), ": must be > 0");
    w.shear_modulus = young / (2.0 * (1.0 + w.poisson));
  } else {
    const auto table = beside(scene, m.text("table"));
    w.table = ShearModulusTable::from_csv(table);
    w.potential = s.material_model == "equivalent_strain_potential";
    if (s.material_model == "equivalent_strain_table")
      w.volumetric_bulk =
          m.choice("bulk_strain", {"equivalent", "volumetric"}, "equivalent") == "volumetric";
  }
  m.done();
}

}  // namespace

SolidSetup read_solid_setup(const Scene& scene, const Node& root) {
  SolidSetup s;
  const Node time = root.child("time");
  s.dt = time.quantity_or_word("solid_dt", Dim::time, "auto", std::nullopt);
  UROSIM_CHECK(!s.dt || *s.dt > 0, time.path_of("solid_dt"), ": must be > 0 s or auto");
  s.safety = time.quantity("safety", Dim::none, 0.9);
  UROSIM_CHECK(s.safety > 0 && s.safety <= 1, time.path_of("safety"), ": ", s.safety,
               " is outside (0, 1]");
  s.end_time = time.quantity("end", Dim::time, 0.0);
  time.has("fluid_dt");
  time.done();

  if (auto out = root.optional_child("output")) {
    s.fields_every = out->quantity("fields_every", Dim::time, 0.0);
    s.series_every = out->quantity("series_every", Dim::time, 0.0);
    out->has("dir");
    out->has("probes");
    out->done();
  }

  const Node solid = root.child("solid");
  s.threads = static_cast<int>(solid.integer("threads", omp_get_num_procs()));
  UROSIM_CHECK(s.threads >= 1, solid.path_of("threads"), ": must be >= 1");
  read_mesh(scene, solid.child("mesh"), s);
  s.quality = check_mesh(s.mesh, s.mesh_source);
  if (auto ib = solid.optional_child("ib_points")) {
    // Until the fluid exists its cell size is a parameter here; write_mesh_outputs builds them.
    s.ib_points_h = ib->quantity("h", Dim::length);
    UROSIM_CHECK(*s.ib_points_h > 0, ib->path_of("h"), ": ", *s.ib_points_h,
                 " cm; accepted: > 0 cm (the smallest fluid cell size, e.g. 0.036 cm)");
    ib->done();
    const bool lumen_grid = !s.mesh.rings.empty() && s.mesh.rings.front().lumen.size() >= 3;
    UROSIM_CHECK(lumen_grid, ib->path(), ": the mesh (", s.mesh_source,
                 ") has no section rings with lumen nodes; accepted: generate: ureter, or a Gmsh "
                 "file with ring_NNNN node sets and a lumen surface");
  }
  read_material(scene, solid.child("material"), s);

  if (auto solve = solid.optional_child("solve")) {
    // The relaxation keys are read in both modes, so that one --set of `mode` switches a scene
    // between them; in a dynamic run `ramp` ramps the loads and the tolerances are unused.
    s.quasi_static =
        solve->choice("mode", {"dynamic", "quasi_static"}, "dynamic") == "quasi_static";
    RelaxationOptions& r = s.relaxation;
    r.ramp = solve->quantity("ramp", Dim::time, 0.0);
    UROSIM_CHECK(r.ramp >= 0, solve->path_of("ramp"), ": must be >= 0 s");
    r.adaptive_dt = !s.dt.has_value();
    r.safety = s.safety;
    r.force_tolerance = solve->quantity("force_tolerance", Dim::none, r.force_tolerance);
    r.kinetic_tolerance = solve->quantity("kinetic_tolerance", Dim::none, r.kinetic_tolerance);
    r.max_steps = solve->integer("max_steps", r.max_steps);
    r.estimate_every = static_cast<int>(solve->integer("estimate_every", r.estimate_every));
    UROSIM_CHECK(r.max_steps > 0 && r.estimate_every > 0, solve->path(),
                 ": max_steps and estimate_every must be > 0");
    s.mass_damping = solve->quantity("mass_damping", Dim::frequency, 0.0);
    UROSIM_CHECK(!s.quasi_static || s.mass_damping == 0, solve->path_of("mass_damping"),
                 ": dynamic relaxation estimates its own damping; remove it or use mode: dynamic");
    if (auto ms = solve->optional_child("mass_scaling")) {
      s.mass_scaling_dt = ms->quantity("dt", Dim::time);
      UROSIM_CHECK(*s.mass_scaling_dt > 0, ms->path_of("dt"), ": ", *s.mass_scaling_dt,
                   " s must be > 0");
      if (ms->has("modulus")) {
        s.mass_scaling_modulus = ms->quantity("modulus", Dim::pressure);
        UROSIM_CHECK(*s.mass_scaling_modulus > 0, ms->path_of("modulus"), ": ",
                     *s.mass_scaling_modulus, " Ba must be > 0");
      }
      UROSIM_CHECK(!s.quasi_static, ms->path(),
                   ": mass scaling is for dynamic runs (a relaxation's masses are fictitious "
                   "already); remove it or use mode: dynamic");
      ms->done();
    }
    solve->done();
  }
  UROSIM_CHECK(s.quasi_static || s.end_time > 0, time.path_of("end"),
               ": a dynamic run needs an end time > 0 s");
  solid.has("effects");  // read by the effects themselves
  solid.done();
  return s;
}

}  // namespace urosim::solid
