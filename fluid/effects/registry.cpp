#include "fluid/effects/registry.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "common/error.hpp"

namespace urosim::fluid {

namespace {

int read_axis(const Node& n, const std::string& key) {
  return n.choice(key, {"x", "y", "z"})[0] - 'x';
}

// The shape's keys, common to both walls: shape, its axis (or normal), centre, size, span.
geometry::WallShape read_shape(const Node& n, const Grid& g,
                               const std::vector<std::string>& shapes) {
  using K = geometry::WallShape::Kind;
  geometry::WallShape s;
  s.kind = geometry::wall_shape_kind(n.choice("shape", shapes));
  for (int d = 0; d < 3; ++d) {
    s.box[d] = {g.lower[d], g.upper[d]};
    s.centre[d] = 0.5 * (g.lower[d] + g.upper[d]);
  }
  if (n.has("centre")) {
    const auto c = n.quantities("centre", Dim::length, 3);
    for (int d = 0; d < 3; ++d)
      s.centre[d] = c[d];
  }
  if (s.kind == K::kChannel)
    s.axis = read_axis(n, "normal");
  else if (s.kind != K::kSphere)
    s.axis = read_axis(n, "axis");
  if (n.has("span")) {
    UROSIM_CHECK(s.kind != K::kChannel && s.kind != K::kSphere, n.path_of("span"),
                 ": only a tube, a duct or a cylinder runs along a span");
    const auto sp = n.quantities("span", Dim::length, 2);
    s.box[s.axis] = {sp[0], sp[1]};
  }
  return s;
}

double read_spacing(const Node& n, const Grid& g) {
  const double h = std::min({g.h(0), g.h(1), g.h(2)});
  const double spacing = n.quantity("spacing", Dim::length, h);
  UROSIM_CHECK(spacing > 0 && spacing <= h * (1 + 1e-12), n.path_of("spacing"), ": ", spacing,
               " cm puts the points more than a fluid cell (h = ", h,
               " cm) apart, and the fluid leaks between them; accepted: 0 < spacing <= h");
  return spacing;
}

std::array<double, 3> read_lumen_force(const Node& n, const geometry::WallShape& s) {
  if (!n.has("lumen_force")) return {};
  using K = geometry::WallShape::Kind;
  UROSIM_CHECK(s.kind != K::kCylinder && s.kind != K::kSphere, n.path_of("lumen_force"),
               ": a cylinder or a sphere encloses no lumen");
  const auto f = n.quantities("lumen_force", Dim::none, 3);
  return {f[0], f[1], f[2]};
}

// shape: ureter: the lumen swept along the centre line (common/geometry/swept_lumen.hpp), its
// axis the direction the line mostly runs (its flow-rate cuts are normal to it).
geometry::WallShape read_ureter(const Node& n, const std::filesystem::path& base_dir) {
  geometry::WallShape s;
  s.kind = geometry::WallShape::Kind::kUreter;
  auto lumen =
      std::make_shared<geometry::SweptLumen>(geometry::SweptLumen::from_scene(n, base_dir));
  const auto a = lumen->centre(lumen->segment()[0]), b = lumen->centre(lumen->segment()[1]);
  s.axis = 0;
  for (int d = 1; d < 3; ++d)
    if (std::abs(b[d] - a[d]) > std::abs(b[s.axis] - a[s.axis])) s.axis = d;
  s.centre = a;
  s.radius = lumen->max_radius();
  s.lumen = std::move(lumen);
  return s;
}

// outside_drag: {relaxation_time: 1e-6 s, offset: 0}: a drag on the fluid outside the lumen
// (wall.hpp), from `offset` cells beyond the wall.
void read_outside_drag(const Node& n, const geometry::WallShape& s, Wall& w) {
  const auto drag = n.optional_child("outside_drag");
  if (!drag) return;
  using K = geometry::WallShape::Kind;
  UROSIM_CHECK(s.kind != K::kCylinder && s.kind != K::kSphere, n.path_of("outside_drag"),
               ": a cylinder or a sphere encloses no lumen");
  const double tau = drag->quantity("relaxation_time", Dim::time);
  UROSIM_CHECK(tau > 0, drag->path_of("relaxation_time"), ": ", tau,
               " s must be > 0 (1e-6 s holds the fluid at rest for any fluid step above it)");
  const double offset = drag->quantity("offset", Dim::none, 0.0);
  UROSIM_CHECK(offset >= 0, drag->path_of("offset"), ": ", offset,
               " must be >= 0 (cells beyond the wall)");
  drag->done();
  w.set_outside_drag(tau, offset);
}

Wall rigid_wall(const Node& n, const Grid& g, double retraction,
                const std::filesystem::path& base_dir) {
  using K = geometry::WallShape::Kind;
  geometry::WallShape s;
  if (n.has("shape") && n.text("shape") == "ureter") {
    s = read_ureter(n, base_dir);
    s.cell = g.spacing();
    n.choice("shape", geometry::wall_shape_names());
  } else {
    s = read_shape(n, g, geometry::wall_shape_names());
    switch (s.kind) {
      case K::kDuct:
        s.radius = 0.5 * n.quantity("side", Dim::length);
        break;
      case K::kChannel:
        s.radius = 0.5 * n.quantity("gap", Dim::length);
        break;
      default:
        s.radius = n.quantity("radius", Dim::length);
    }
    UROSIM_CHECK(s.radius > 0, n.path(), ": the wall's size must be > 0 cm");
  }
  const double spacing = read_spacing(n, g);
  const auto force = read_lumen_force(n, s);
  Wall w("rigid_wall", s, spacing, retraction, nullptr, s.axis, force);
  read_outside_drag(n, s, w);
  n.done();
  return w;
}

Wall prescribed_wall(const Node& n, const Grid& g, double retraction) {
  geometry::WallShape s = read_shape(n, g, {"tube", "channel"});
  const bool channel = s.kind == geometry::WallShape::Kind::kChannel;
  const int along = channel ? read_axis(n, "along") : s.axis;
  UROSIM_CHECK(!channel || along != s.axis, n.path_of("along"),
               ": the wave runs along the planes, not ",
               "across them (normal and along must differ)");
  std::unique_ptr<geometry::WallLaw> law;
  double wavelength = 0;
  const std::string motion = n.choice("motion", {"peristaltic_wave", "contraction"});
  if (motion == "peristaltic_wave") {
    wavelength = n.quantity("wavelength", Dim::length);
    law = std::make_unique<geometry::PeristalticWave>(
        n.quantity("mean_radius", Dim::length), n.quantity("amplitude_ratio", Dim::none),
        wavelength, n.quantity("speed", Dim::velocity));
    if (g.periodic[along]) {
      const double length = g.upper[along] - g.lower[along];
      const double waves = length / wavelength;
      UROSIM_CHECK(std::abs(waves - std::round(waves)) < 1e-9 * waves, n.path_of("wavelength"),
                   ": ", wavelength, " cm does not divide the periodic box's ", length,
                   " cm along ", "xyz"[along], " (a whole number of waves)");
    }
  } else {
    law = std::make_unique<geometry::TravellingContraction>(
        n.quantity("radius", Dim::length), n.quantity("depth", Dim::none),
        n.quantity("length", Dim::length), n.quantity("speed", Dim::velocity),
        n.quantity("start", Dim::length));
  }
  s.radius = law->max_radius();
  const double spacing = read_spacing(n, g);
  std::array<double, 3> force = read_lumen_force(n, s);
  if (n.has("pressure_rise")) {
    UROSIM_CHECK(motion == "peristaltic_wave" && !n.has("lumen_force"), n.path_of("pressure_rise"),
                 ": a rise per wavelength, for a peristaltic_wave without lumen_force");
    // p(s + lambda) - p(s) = dP: the mean gradient dP / lambda, imposed as the force density
    // -dP / lambda on the lumen (the box is periodic, so the pressure itself cannot rise).
    force[along] = -n.quantity("pressure_rise", Dim::pressure) / wavelength;
  }
  n.done();
  return Wall("prescribed_wall", s, spacing, retraction, std::move(law), along, force);
}

}  // namespace

std::vector<std::string> fluid_effect_names() {
  return {"rigid_wall", "prescribed_wall"};
}

Wall make_wall_effect(const std::string& name, const Node& node, const Grid& grid,
                      double retraction, const std::filesystem::path& base_dir) {
  if (name == "rigid_wall") return rigid_wall(node, grid, retraction, base_dir);
  if (name == "prescribed_wall") return prescribed_wall(node, grid, retraction);
  throw InputError(cat(node.path(), ": unknown fluid effect '", name,
                       "'; accepted: rigid_wall, prescribed_wall"));
}

}  // namespace urosim::fluid
