// The ureter diagnostics (solid/ureter_diagnostics): ring figures of a generated tube against
// its polygon geometry, scaled and translated rings, the probe pressure from a fake contact view,
// the scene keys, and the results and files of a run with a known pulse.
#include "solid/ureter_diagnostics.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "common/units.hpp"
#include "solid/effects/contact.hpp"
#include "unit/solid/linear_wall.hpp"

namespace urosim::solid {
namespace {

constexpr double kRi = 0.2, kRo = 0.3, kLength = 2.0;
constexpr int kAround = 16, kAlong = 8;

// The tube with one ring per z layer, built here from the coordinates (independent of whatever
// rings the generator makes): contours counter-clockwise about +z.
TetMesh tube_with_rings() {
  TubeSpec t;
  t.inner_radius = kRi;
  t.outer_radius = kRo;
  t.length = kLength;
  t.around = kAround;
  t.through = 2;
  t.along = kAlong;
  TetMesh mesh = generate_tube(t);
  mesh.rings.assign(kAlong + 1, MeshRing{});
  const double dz = kLength / kAlong;
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const double* X = &mesh.x[3 * n];
    MeshRing& ring = mesh.rings[static_cast<int>(std::lround(X[2] / dz))];
    ring.nodes.push_back(n);
    const double r = std::hypot(X[0], X[1]);
    if (std::abs(r - kRi) < 1e-9) ring.lumen.push_back(n);
    if (std::abs(r - kRo) < 1e-9) ring.outer.push_back(n);
  }
  for (int k = 0; k <= kAlong; ++k) {
    MeshRing& ring = mesh.rings[k];
    ring.arc_length = k * dz;
    ring.centre = {0, 0, k * dz};
    ring.tangent = {0, 0, 1};
    for (auto* contour : {&ring.lumen, &ring.outer})
      std::sort(contour->begin(), contour->end(), [&](int a, int b) {
        return std::atan2(mesh.x[3 * a + 1], mesh.x[3 * a]) <
               std::atan2(mesh.x[3 * b + 1], mesh.x[3 * b]);
      });
  }
  return mesh;
}

double polygon_area(double r, int n) {
  return 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n);
}

TEST(RingFigures, ReferenceTubeIsItsPolygons) {
  const TetMesh mesh = tube_with_rings();
  for (const MeshRing& ring : mesh.rings) {
    ASSERT_EQ(ring.lumen.size(), static_cast<std::size_t>(kAround));
    const RingFigures f = ring_figures(ring, mesh.x);
    EXPECT_NEAR(f.lumen_area, polygon_area(kRi, kAround), 1e-12 * polygon_area(kRi, kAround));
    EXPECT_NEAR(f.outer_radius, kRo, 1e-12);
    EXPECT_NEAR(f.lumen_radius, kRi, 1e-12);
    EXPECT_NEAR(f.centre[0], 0, 1e-12);
    EXPECT_NEAR(f.centre[1], 0, 1e-12);
    EXPECT_NEAR(f.centre[2], ring.arc_length, 1e-12);
  }
}

// Every section scaled by s about its centre: area fraction s^2, outer radius change (s - 1) ro;
// then translated by d (with an axial part): drift |d| and no change of area or radius.
TEST(UreterDiagnostics, ScaledAndTranslatedRings) {
  const TetMesh mesh = tube_with_rings();
  UreterDiagnostics d(mesh, {});
  ASSERT_TRUE(d.has_rings());
  const double s = 0.7;
  std::vector<double> x = mesh.x;
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    x[3 * n] *= s;
    x[3 * n + 1] *= s;
  }
  d.sample(0.0, x, std::nullopt, {});
  for (const auto& r : d.last_rings()) {
    EXPECT_NEAR(r.lumen_area_fraction, s * s, 1e-12);
    EXPECT_NEAR(r.outer_radius_change, (s - 1) * kRo, 1e-12);
    EXPECT_NEAR(r.centre_drift, 0, 1e-12);
    EXPECT_FALSE(r.closed);
  }
  const std::array<double, 3> shift{0.03, -0.04, 0.12};
  x = mesh.x;
  for (int n = 0; n < mesh.num_nodes(); ++n)
    for (int c = 0; c < 3; ++c)
      x[3 * n + c] += shift[c];
  d.sample(1.0, x, std::nullopt, {});
  for (const auto& r : d.last_rings()) {
    EXPECT_NEAR(r.centre_drift, 0.13, 1e-12);
    EXPECT_NEAR(r.lumen_area_fraction, 1.0, 1e-12);
    EXPECT_NEAR(r.outer_radius_change, 0.0, 1e-12);
  }
  // The lumen nodes pulled almost onto the centre: closed.
  for (const MeshRing& ring : mesh.rings)
    for (int n : ring.lumen)
      for (int c = 0; c < 2; ++c)
        x[3 * n + c] = shift[c] + 0.2 * mesh.x[3 * n + c];
  d.sample(2.0, x, std::nullopt, {});
  for (const auto& r : d.last_rings())
    EXPECT_TRUE(r.closed);
  const auto results = d.results();
  EXPECT_NEAR(results.at("max_centre_drift_cm"), 0.13, 1e-3);  // the last sample moved centres
  EXPECT_NEAR(results.at("max_outer_radial_displacement_cm"), (1 - s) * kRo, 1e-12);
  EXPECT_NEAR(results.at("max_diameter_reduction_percent"), 100 * (1 - s), 1e-9);
  EXPECT_LT(results.at("min_lumen_area_fraction"), 0.06);
  EXPECT_EQ(results.at("max_closed_rings"), kAlong + 1);
  EXPECT_EQ(results.count("peak_contact_pressure_mmHg"), 0u) << "no contact, no pressure";
}

// A fake contact on the lumen faces: a face in the probe's band (centroid arc length within half
// a ring spacing) counts its force and, when the force is not zero, its area; faces outside the
// band count nothing.
TEST(ProbeContactPressure, ForcesOverLoadedAreasInTheBand) {
  const TetMesh mesh = tube_with_rings();
  const auto& faces = mesh.face_sets.at("inner");
  std::vector<double> node_arc(mesh.num_nodes(), std::nan(""));
  for (const MeshRing& ring : mesh.rings)
    for (int n : ring.nodes)
      node_arc[n] = ring.arc_length;
  const double spacing = kLength / kAlong, probe = 4 * spacing;
  std::vector<double> force(faces.size()), area(faces.size());
  double expected_force = 0, expected_area = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    double z = 0;
    for (int v : faces[f])
      z += mesh.x[3 * v + 2] / 3;
    area[f] = 0.01 + 0.001 * (f % 7);
    force[f] = f % 3 == 0 ? 0.0 : 2.0 + f % 5;
    if (std::abs(z - probe) <= 0.5 * spacing && force[f] != 0) {
      expected_force += force[f];
      expected_area += area[f];
    }
  }
  ASSERT_GT(expected_area, 0);
  const ContactView view{faces, force, area, -0.001, 0.5};
  const double p = probe_contact_pressure(view, node_arc, probe, 0.5 * spacing);
  EXPECT_NEAR(p, expected_force / expected_area, 1e-12 * p);
  // Far from every face: nothing.
  EXPECT_EQ(probe_contact_pressure(view, node_arc, 10 * kLength, 0.5 * spacing), 0.0);
  // All forces zero: 0, not 0/0.
  const std::vector<double> none(faces.size(), 0.0);
  EXPECT_EQ(probe_contact_pressure({faces, none, area, 0, 0}, node_arc, probe, 0.5 * spacing), 0);
}

UreterOutputOptions read(const std::string& yaml) {
  const Node root(YAML::Load(yaml), "");
  return read_ureter_output(root);
}

// The scene keys: read through the checked Node API before the output block's done(), which then
// accepts them; bad probes are errors naming the key.
TEST(UreterOutput, SceneKeys) {
  const Node root(YAML::Load("output: {series_every: 1 ms, probes: [{name: mid, arc_length: "
                             "10.5 mm}, {name: b, at: [0, 0, 1 cm]}], observe_node: [0, 0.2, 1], "
                             "smoothing: {window: 0.1 s, order: 2}, snapshots: [1 s, 500 ms]}"),
                  "");
  const UreterOutputOptions o = read_ureter_output(root);
  ASSERT_EQ(o.probes.size(), 2u);
  EXPECT_EQ(o.probes[0].name, "mid");
  EXPECT_NEAR(*o.probes[0].arc_length, 1.05, 1e-12);
  EXPECT_EQ((*o.probes[1].at)[2], 1.0);
  ASSERT_TRUE(o.observe_point.has_value());
  EXPECT_EQ((*o.observe_point)[1], 0.2);
  EXPECT_EQ(o.smoothing_window, 0.1);
  EXPECT_EQ(o.smoothing_order, 2);
  EXPECT_EQ(o.snapshots, (std::vector<double>{0.5, 1.0}));
  const Node out = root.child("output");
  out.has("series_every");
  EXPECT_NO_THROW(out.done());

  EXPECT_EQ(*read("output: {observe_node: 17}").observe_index, 17);
  EXPECT_THROW(read("output: {probes: [{name: a, at: [0, 0, 1], arc_length: 1}]}"), InputError);
  EXPECT_THROW(read("output: {probes: [{name: a}]}"), InputError);
  EXPECT_THROW(read("output: {probes: [{name: a, arc_length: 1, radius: 2}]}"), InputError);
  EXPECT_THROW(read("output: {probes: [{name: a, arc_length: 1}, {name: a, arc_length: 2}]}"),
               InputError);
  EXPECT_THROW(read("output: {probes: [{name: 'a b', arc_length: 1}]}"), InputError);
  EXPECT_THROW(read("output: {smoothing: {window: 0.1 s, oder: 2}}"), InputError);
  EXPECT_THROW(read("output: {observe_node: -1}"), InputError);

  const TetMesh mesh = tube_with_rings();
  EXPECT_THROW(UreterDiagnostics(mesh, read("output: {probes: [{name: a, arc_length: 5 cm}]}")),
               InputError);
  EXPECT_THROW(UreterDiagnostics(mesh, read("output: {observe_node: 100000}")), InputError);
  TetMesh plain = mesh;
  plain.rings.clear();
  EXPECT_THROW(UreterDiagnostics(plain, read("output: {probes: [{name: a, arc_length: 1}]}")),
               InputError);
  const UreterDiagnostics at(mesh, read("output: {probes: [{name: a, at: [0.01, 0, 0.74]}]}"));
  EXPECT_NEAR(at.probe_arc_length(0), 0.75, 1e-12) << "the nearest ring centre";
  EXPECT_EQ(at.probe_ring(0), 3);
}

// A run with a known pulse: the probe's band carries a Gaussian pressure in time (amplitude
// 20 mmHg, sigma 0.2 s); the smoothed peak and the widths match the Gaussian (the 0.1 s window
// barely changes so broad a pulse), the observation node averages its elements, and finish()
// leaves probes.csv and rings.csv and no .part file.
TEST(UreterDiagnostics, PulseResultsAndFiles) {
  const TetMesh mesh = tube_with_rings();
  const auto dir =
      std::filesystem::temp_directory_path() / ("urosim_ureter_diag_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  UreterDiagnostics d(mesh, read("output: {probes: [{name: mid, arc_length: 1 cm}], "
                                 "observe_node: 0, smoothing: {window: 0.1 s, order: 3}}"));
  d.open(dir);
  EXPECT_TRUE(std::filesystem::exists(dir / "probes.part.csv"));
  const auto& faces = mesh.face_sets.at("inner");
  std::vector<double> force(faces.size()), area(faces.size(), 0.01);
  std::vector<double> vm(mesh.num_tets());
  for (int e = 0; e < mesh.num_tets(); ++e)
    vm[e] = e;
  double vm_expected = 0;
  int incident = 0;
  for (int e = 0; e < mesh.num_tets(); ++e)
    for (int v : mesh.tets[e])
      if (v == 0) vm_expected += e, ++incident;
  vm_expected /= incident;
  const double mmhg = parse_quantity("1 mmHg", Dim::pressure, "");
  const double sigma = 0.2, centre = 1.0, amplitude = 20.0;
  for (int i = 0; i <= 2000; ++i) {
    const double t = i * 1e-3;
    const double p = amplitude * mmhg * std::exp(-0.5 * std::pow((t - centre) / sigma, 2));
    for (std::size_t f = 0; f < faces.size(); ++f)
      force[f] = p * area[f];
    d.sample(t, mesh.x, ContactView{faces, force, area, -1e-4, 0.0}, vm);
  }
  Summary summary("test");
  d.finish(dir, summary);
  const auto r = d.results();
  EXPECT_NEAR(r.at("peak_contact_pressure_mmHg"), amplitude, 1e-3 * amplitude);
  EXPECT_NEAR(r.at("mid_peak_contact_pressure_raw_mmHg"), amplitude, 1e-9);
  EXPECT_NEAR(r.at("mid_peak_time_s"), centre, 1e-9);
  const double half = 2 * sigma * std::sqrt(2 * std::log(2.0));
  const double full = 2 * sigma * std::sqrt(2 * std::log(50.0));
  EXPECT_NEAR(r.at("pulse_half_width_s"), half, 2e-3 * half);
  EXPECT_NEAR(r.at("pulse_duration_s"), full, 2e-3 * full);
  EXPECT_EQ(r.at("mid_pulse_complete"), 1.0);
  EXPECT_NEAR(r.at("min_signed_gap_cm"), -1e-4, 1e-15);
  EXPECT_NEAR(r.at("min_gap_over_wall_thickness"), -1e-4 / (kRo - kRi), 1e-12);
  EXPECT_NEAR(r.at("observe_node_von_mises_peak"), vm_expected, 1e-9);
  EXPECT_NEAR(r.at("observe_node_von_mises_end"), vm_expected, 1e-9);
  EXPECT_TRUE(std::filesystem::exists(dir / "probes.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "rings.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "probes.part.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "rings.part.csv"));
  std::ifstream probes(dir / "probes.csv");
  std::string header;
  std::getline(probes, header);
  EXPECT_EQ(header,
            "time_s,mid_contact_pressure_mmHg,mid_contact_pressure_smoothed_mmHg,"
            "mid_outer_radius_change_cm,mid_lumen_area_fraction");
  EXPECT_EQ(summary.yaml()["files"]["probes"].as<std::string>(), "probes.csv");
  EXPECT_TRUE(summary.yaml()["definitions"]["pulse_duration_s"].IsDefined());
  std::filesystem::remove_all(dir);
}

// The hook (find_contact) on the real contact effect: a tube whose lumen is squeezed flat through
// itself by `depth` over its middle (|x| <= 0.05 cm, blending into a flattened ellipse towards the
// sides; only lumen nodes move). The view spans the effect's faces, and a run without the effect
// finds none. The probe in the middle reads a pressure of the order of the penalty's traction
// k_n x depth: the patch is three nodes wide, so the partly loaded faces at its edges count their
// whole area (about half of k_n depth here; the exact formula is tested on a fake view above).
TEST(FindContact, ViewsTheContactEffect) {
  TubeSpec t;
  t.inner_radius = 0.1;
  t.outer_radius = 0.25;
  t.length = 2.0;
  t.around = 16;
  t.through = 2;
  t.along = 10;
  const SolidModel model(generate_tube(t), linear_wall(0.0));
  std::vector<std::unique_ptr<SolidEffect>> effects;
  effects.push_back(std::make_unique<Contact>(
      Node(YAML::Load("{surface: inner}"), "solid.effects.0.contact"), model));
  const auto* contact = dynamic_cast<const Contact*>(effects.front().get());
  SolidSolver solver(model, std::move(effects), 1e-6);
  EXPECT_FALSE(find_contact(SolidSolver(model, {}, 1e-6)).has_value());

  const double depth = 0.3 * contact->max_depth();
  SolidState s = solver.state();
  for (int v : model.mesh().node_sets.at("inner")) {
    const double xv = s.x[3 * v], yv = s.x[3 * v + 1];
    const double u = std::clamp((std::abs(xv) - 0.05) / 0.04, 0.0, 1.0);
    const double b = 1 - u * u * (3 - 2 * u);
    s.x[3 * v + 1] = (yv > 0 ? 1 : -1) * ((1 - b) * 0.3 * std::abs(yv) - b * 0.5 * depth);
  }
  std::vector<double> f(s.x.size(), 0.0);
  solver.effects().front()->add_forces(s, 0.0, 1.0, f);
  const auto view = find_contact(solver);
  ASSERT_TRUE(view.has_value());
  EXPECT_EQ(view->faces.size(), model.mesh().face_sets.at("inner").size());
  EXPECT_EQ(view->face_force.size(), view->faces.size());
  EXPECT_EQ(view->face_area.size(), view->faces.size());
  EXPECT_NEAR(view->min_signed_gap, -depth, 1e-9);
  EXPECT_GT(view->energy, 0);

  UreterDiagnostics d(model.mesh(), read("output: {probes: [{name: mid, arc_length: 1 cm}]}"));
  d.sample(0.0, s.x, view, {});
  const double p = d.last_probe_pressures()[0], expected = contact->penalty_stiffness() * depth;
  std::printf("probe %.4e Ba, k_n depth %.4e Ba\n", p, expected);
  EXPECT_GT(p, 0.25 * expected);
  EXPECT_LT(p, 1.5 * expected);
}

}  // namespace
}  // namespace urosim::solid
