// The swept ureter wall (solid/mesh_ureter.hpp), its scene keys, its rings through Gmsh, and the
// lumen's IB points (solid/mesh_outputs.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/geometry/cross_section.hpp"
#include "common/scene.hpp"
#include "solid/mesh.hpp"
#include "solid/mesh_outputs.hpp"
#include "solid/mesh_ureter.hpp"
#include "solid/solid_setup.hpp"

namespace urosim::solid {
namespace {

namespace fs = std::filesystem;
using P3 = std::array<double, 3>;

P3 node(const TetMesh& m, int n) {
  return {m.x[3 * n], m.x[3 * n + 1], m.x[3 * n + 2]};
}
P3 sub(const P3& a, const P3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
double dot(const P3& a, const P3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
P3 cross(const P3& a, const P3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
P3 face_normal(const TetMesh& m, const std::array<int, 3>& f) {
  return cross(sub(node(m, f[1]), node(m, f[0])), sub(node(m, f[2]), node(m, f[0])));
}
P3 face_centroid(const TetMesh& m, const std::array<int, 3>& f) {
  P3 c{0, 0, 0};
  for (int n : f)
    for (int i = 0; i < 3; ++i)
      c[i] += node(m, n)[i] / 3;
  return c;
}

fs::path default_line_file() {
  return fs::path(UROSIM_SOURCE_DIR) / "configs/geometry/centerline_default.csv";
}

fs::path temp_path(const std::string& suffix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return fs::temp_directory_path() /
         (std::string("urosim_") + info->test_suite_name() + "_" + info->name() + suffix);
}

/// Runs f, expects an InputError whose one-line message contains every fragment.
void expect_input_error(const std::function<void()>& f, const std::vector<std::string>& fragments) {
  try {
    f();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    for (const auto& frag : fragments)
      EXPECT_NE(msg.find(frag), std::string::npos) << "missing '" << frag << "' in: " << msg;
  }
}

UreterMeshSpec straight_spec(double length, double s0, double s1) {
  UreterMeshSpec s;
  s.centerline = geometry::Centerline::straight(length);
  s.segment = std::array<double, 2>{s0, s1};
  return s;
}

/// The wall area of the sampled contours: the exact cross-section of the piecewise-linear wall.
double sampled_wall_area(const UreterMeshSpec& s) {
  const geometry::SectionPoints p = s.section.points(s.around);
  return geometry::polygon_area(p.outer) - geometry::polygon_area(p.inner);
}

TEST(MeshUreter, CountsOfEveryResolutionOnTheDefaultLine) {
  UreterMeshSpec s;
  s.centerline = geometry::Centerline::read_csv(default_line_file());
  const int rings = static_cast<int>(std::ceil(s.centerline.length() / 0.7)) + 1;
  EXPECT_EQ(rings, 34);  // 23 cm at 0.7 cm (Table 4.1's Mesh 4 has 31 rings over about 21 cm)
  const std::map<std::string, int> expected_section = {
      {"mesh1", 420}, {"mesh2", 248}, {"mesh3", 138}, {"mesh4", 60}, {"mesh5", 40}};
  for (const UreterResolution& r : ureter_resolutions()) {
    s.resolution = r.name;
    s.around = r.around;
    s.layers = r.layers;
    EXPECT_EQ(r.nodes_per_section(), expected_section.at(r.name)) << r.name;
    EXPECT_LE(std::abs(r.nodes_per_section() - r.table_nodes_per_section), 1) << r.name;
    const TetMesh m = generate_ureter(s);
    EXPECT_EQ(m.num_nodes(), rings * r.around * r.layers) << r.name;
    EXPECT_EQ(m.num_tets(), 6 * (rings - 1) * r.around * (r.layers - 1)) << r.name;
    EXPECT_EQ(m.rings.size(), size_t(rings)) << r.name;
    EXPECT_EQ(m.node_sets.at("lumen").size(), size_t(rings * r.around)) << r.name;
    EXPECT_EQ(m.node_sets.at("end_distal").size(), size_t(r.around * r.layers)) << r.name;
    const MeshQuality q = check_mesh(m, "generated ureter");  // throws on a non-positive volume
    EXPECT_GT(q.min_altitude, 0) << r.name;
  }
  EXPECT_EQ(ureter_resolution("mesh4").table_nodes_per_section, 61);
}

TEST(MeshUreter, StraightSegmentVolumeIsWallAreaTimesLength) {
  for (int layers : {2, 3, 5}) {
    UreterMeshSpec s = straight_spec(6.0, 1.0, 4.3);
    s.layers = layers;
    const TetMesh m = generate_ureter(s);
    const MeshQuality q = check_mesh(m, "generated ureter");
    // Planar sections on parallel planes: the Kuhn tetrahedra tile the prisms exactly.
    EXPECT_NEAR(q.total_volume / (sampled_wall_area(s) * 3.3), 1.0, 1e-10) << layers;
    EXPECT_NEAR(m.rings.front().arc_length, 1.0, 1e-12);
    EXPECT_NEAR(m.rings.back().arc_length, 4.3, 1e-12);
    EXPECT_EQ(m.rings.size(), 6u);  // ceil(3.3 / 0.7) = 5 intervals
  }
}

TEST(MeshUreter, CurvedDefaultLineVolumeIsCloseToWallAreaTimesLength) {
  UreterMeshSpec s;
  s.centerline = geometry::Centerline::read_csv(default_line_file());
  const TetMesh m = generate_ureter(s);
  const MeshQuality q = check_mesh(m, "generated ureter");
  // Pappus: a section swept along a curve with its centroid on the line encloses area x length;
  // the mesh joins rings by chords, which are shorter than the arc by (ds kappa)^2 / 24: 8e-4 at
  // the tightest bend (radius 5 cm, ds 0.68 cm), less on average, and nothing on the straight
  // parts. The 1e-3 bound is that chord error; the 1% of the brief would also pass.
  const double ratio = q.total_volume / (sampled_wall_area(s) * s.centerline.length());
  EXPECT_LT(ratio, 1.0);
  EXPECT_GT(ratio, 1.0 - 1e-3);
}

TEST(MeshUreter, BoundaryFacesAreTheFourSetsEachOnceAndOutward) {
  const UreterMeshSpec s = straight_spec(6.0, 0.0, 6.0);
  const TetMesh m = generate_ureter(s);
  std::map<std::array<int, 3>, std::string> owner;  // sorted triple -> set
  size_t in_sets = 0;
  for (const auto& [name, faces] : m.face_sets) {
    for (const auto& f : faces) {
      auto key = f;
      std::sort(key.begin(), key.end());
      EXPECT_TRUE(owner.emplace(key, name).second) << "face in two sets: " << name;
    }
    in_sets += faces.size();
  }
  EXPECT_EQ(m.face_sets.size(), 4u);
  const auto boundary = boundary_faces(m);
  EXPECT_EQ(boundary.size(), in_sets);
  for (auto f : boundary) {
    std::sort(f.begin(), f.end());
    EXPECT_EQ(owner.count(f), 1u);
  }
  // Expected counts: 2 triangles per quad of each surface.
  EXPECT_EQ(m.rings.size(), 10u);  // ceil(6 / 0.7) = 9 intervals
  EXPECT_EQ(m.face_sets.at("lumen").size(), size_t(2 * 9 * 30));
  EXPECT_EQ(m.face_sets.at("end_proximal").size(), size_t(2 * 30 * 1));
  // Outward: the lumen faces face the axis, the outer faces away, the ends along -z and +z.
  for (const auto& f : m.face_sets.at("lumen")) {
    const P3 c = face_centroid(m, f);
    EXPECT_LT(dot(face_normal(m, f), {c[0], c[1], 0}), 0);
  }
  for (const auto& f : m.face_sets.at("outer")) {
    const P3 c = face_centroid(m, f);
    EXPECT_GT(dot(face_normal(m, f), {c[0], c[1], 0}), 0);
  }
  for (const auto& f : m.face_sets.at("end_proximal"))
    EXPECT_LT(face_normal(m, f)[2], 0);
  for (const auto& f : m.face_sets.at("end_distal"))
    EXPECT_GT(face_normal(m, f)[2], 0);
  // Node sets: the faces' nodes.
  for (const auto& [name, faces] : m.face_sets) {
    std::set<int> nodes;
    for (const auto& f : faces)
      nodes.insert(f.begin(), f.end());
    EXPECT_EQ(std::vector<int>(nodes.begin(), nodes.end()), m.node_sets.at(name)) << name;
  }
  EXPECT_EQ(m.node_sets.at("all").size(), size_t(m.num_nodes()));
}

TEST(MeshUreter, RingsPartitionTheNodesAndLineUpTheirColumns) {
  UreterMeshSpec s;
  s.centerline = geometry::Centerline::read_csv(default_line_file());
  s.segment = std::array<double, 2>{2.0, 12.5};
  s.layers = 3;
  const TetMesh m = generate_ureter(s);
  std::vector<int> seen(m.num_nodes(), 0);
  const double spacing = (12.5 - 2.0) / (m.rings.size() - 1.0);
  const auto& lumen_set = m.node_sets.at("lumen");
  const auto& outer_set = m.node_sets.at("outer");
  for (size_t k = 0; k < m.rings.size(); ++k) {
    const MeshRing& r = m.rings[k];
    EXPECT_NEAR(r.arc_length, 2.0 + spacing * k, 1e-12);
    const auto p = s.centerline.position(r.arc_length);
    const auto t = s.centerline.tangent(r.arc_length);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(r.centre[c], p[c], 1e-12);
      EXPECT_NEAR(r.tangent[c], t[c], 1e-12);
    }
    EXPECT_TRUE(std::is_sorted(r.nodes.begin(), r.nodes.end()));
    for (int n : r.nodes)
      ++seen[n];
    ASSERT_EQ(r.lumen.size(), size_t(s.around));
    ASSERT_EQ(r.outer.size(), size_t(s.around));
    for (int j = 0; j < s.around; ++j) {
      EXPECT_EQ(r.lumen[j], m.rings[0].lumen[j] + static_cast<int>(k) * s.around * s.layers);
      EXPECT_TRUE(std::binary_search(lumen_set.begin(), lumen_set.end(), r.lumen[j]));
      EXPECT_TRUE(std::binary_search(outer_set.begin(), outer_set.end(), r.outer[j]));
      // Counter-clockwise about the tangent, on every ring.
      for (const auto* contour : {&r.lumen, &r.outer}) {
        const P3 a = sub(node(m, (*contour)[j]), r.centre);
        const P3 b = sub(node(m, (*contour)[(j + 1) % s.around]), r.centre);
        EXPECT_GT(dot(cross(a, b), r.tangent), 0);
        EXPECT_NEAR(dot(a, r.tangent), 0, 1e-12);  // in the ring's plane
      }
    }
  }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int c) { return c == 1; }));
}

TEST(MeshUreter, GmshRoundTripKeepsTetsSetsAndRings) {
  for (const bool curved : {false, true}) {
    UreterMeshSpec s = straight_spec(6.0, 0.0, 6.0);
    if (curved) s.centerline = geometry::Centerline::read_csv(default_line_file());
    s.layers = 3;
    const TetMesh m = generate_ureter(s);
    const fs::path file = temp_path(curved ? "_curved.msh" : "_straight.msh");
    write_gmsh(file, m);
    const TetMesh r = read_gmsh(file);
    fs::remove(file);
    EXPECT_EQ(r.x, m.x);
    EXPECT_EQ(r.tets, m.tets);
    EXPECT_EQ(r.face_sets, m.face_sets);
    for (const char* name : {"lumen", "outer", "end_proximal", "end_distal"})
      EXPECT_EQ(r.node_sets.at(name), m.node_sets.at(name)) << name;
    EXPECT_EQ(r.node_sets.at("solid"), m.node_sets.at("all"));
    for (const auto& [name, nodes] : r.node_sets)
      EXPECT_NE(name.rfind("ring_", 0), 0u) << name << " left among the node sets";
    ASSERT_EQ(r.rings.size(), m.rings.size());
    for (size_t k = 0; k < m.rings.size(); ++k) {
      EXPECT_EQ(r.rings[k].nodes, m.rings[k].nodes) << k;
      EXPECT_EQ(r.rings[k].lumen, m.rings[k].lumen) << k;
      EXPECT_EQ(r.rings[k].outer, m.rings[k].outer) << k;
      // The centre read back is the mean of the ring's nodes: the line's point by the star's
      // symmetry (30 points, 5 tips), to round-off.
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(r.rings[k].centre[c], m.rings[k].centre[c], 1e-12) << k;
      if (!curved) {
        EXPECT_NEAR(r.rings[k].arc_length, m.rings[k].arc_length, 1e-6) << k;
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(r.rings[k].tangent[c], m.rings[k].tangent[c], 1e-12) << k;
      } else {
        // Chords between centres: shorter than the arc by at most (ds kappa)^2 / 24 per gap,
        // and the tangent of neighbouring centres is the line's to O(ds^2 kappa').
        EXPECT_NEAR(r.rings[k].arc_length, m.rings[k].arc_length, 1e-3) << k;
        EXPECT_GT(dot(r.rings[k].tangent, m.rings[k].tangent), std::cos(0.01)) << k;
      }
    }
  }
}

TEST(MeshUreter, GmshItselfKeepsTheRings) {
  // The rings are plain 0D physical groups: Gmsh reads them and writes them back.
  const fs::path gmsh = "/usr/bin/gmsh";
  if (!fs::exists(gmsh)) GTEST_SKIP() << "no " << gmsh;
  UreterMeshSpec s;
  s.centerline = geometry::Centerline::read_csv(default_line_file());
  const TetMesh m = generate_ureter(s);
  const fs::path ours = temp_path(".msh"), theirs = temp_path("_gmsh.msh");
  write_gmsh(ours, m);
  const std::string command = gmsh.string() + " " + ours.string() +
                              " -0 -format msh41 -save_all -o " + theirs.string() +
                              " > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const TetMesh r = read_gmsh(theirs);
  fs::remove(ours);
  fs::remove(theirs);
  EXPECT_EQ(r.num_tets(), m.num_tets());
  EXPECT_EQ(r.face_sets.at("lumen").size(), m.face_sets.at("lumen").size());
  ASSERT_EQ(r.rings.size(), m.rings.size());
  for (size_t k = 0; k < m.rings.size(); ++k) {
    EXPECT_EQ(r.rings[k].nodes, m.rings[k].nodes) << k;  // Gmsh keeps the node tags
    EXPECT_EQ(r.rings[k].lumen, m.rings[k].lumen) << k;
    EXPECT_EQ(r.rings[k].outer, m.rings[k].outer) << k;
  }
}

TEST(MeshUreter, GeneratorRefusesBadInput) {
  expect_input_error([] { generate_ureter(straight_spec(6.0, 1.0, 6.5)); },
                     {"segment [1, 6.5] cm", "accepted: 0 <= s0 < s1 <= 6 cm"});
  expect_input_error([] { generate_ureter(straight_spec(6.0, 3.0, 3.0)); }, {"segment"});
  expect_input_error([] { (void)ureter_resolution("mesh6"); },
                     {"'mesh6'", "accepted: mesh1, mesh2, mesh3, mesh4, mesh5"});
  UreterMeshSpec s;
  s.layers = 1;
  expect_input_error([&] { generate_ureter(s); }, {"layers = 1", "accepted: 2 or more"});
  s.layers = 2;
  s.element_size = 0;
  expect_input_error([&] { generate_ureter(s); }, {"element_size", "accepted: > 0"});
}

/// A centre line with a quarter turn of radius 0.15 cm after 2 cm straight along z.
fs::path write_tight_bend(const fs::path& file) {
  std::ofstream f(file);
  f << "# tight bend\n";
  for (int k = 0; k <= 20; ++k)
    f << "0, 0, " << 0.1 * k << "\n";
  const double r = 0.15;
  for (int k = 1; k <= 8; ++k) {
    const double phi = 0.5 * std::numbers::pi * k / 8;
    f << "0, " << r - r * std::cos(phi) << ", " << 2.0 + r * std::sin(phi) << "\n";
  }
  for (int k = 1; k <= 10; ++k)
    f << "0, " << r + 0.1 * k << ", " << 2.0 + r << "\n";
  return file;
}

/// read_solid_setup on a scene whose solid.mesh is `mesh` (YAML flow map text).
SolidSetup setup_of(const std::string& mesh, const std::string& extra = "") {
  const fs::path file = temp_path(".yaml");
  {
    std::ofstream f(file);
    f << "scene: t\ntime: {end: 1 ms}\nsolid:\n  threads: 1\n  mesh: " << mesh << "\n"
      << "  material: {model: linear, young: 5 kPa, poisson: 0.35, density: 1 g/cm3, damping: 0.2 "
         "P}\n"
      << extra;
  }
  const Scene scene = Scene::load(file, {});
  SolidSetup s = read_solid_setup(scene, scene.root());
  fs::remove(file);
  return s;
}

TEST(MeshUreterScene, KeysBuildTheMeshAndTheShippedLineIsFound) {
  const SolidSetup a = setup_of(
      "{generate: ureter, resolution: mesh5, centerline: straight, length: 3 cm, "
      "element_size: 5 mm, segment: [0.5 cm, 2.5 cm], cross_section: {shape: star, points: 5, "
      "lumen_area: 2 mm2, depth: 0.3, outer_radius: 0.3 cm}}");
  EXPECT_EQ(a.mesh_kind, "ureter");
  ASSERT_TRUE(a.ureter);
  EXPECT_EQ(a.ureter->around, 20);
  EXPECT_EQ(a.ureter->layers, 2);
  EXPECT_EQ(a.mesh.rings.size(), 5u);  // 2 cm at 0.5 cm
  EXPECT_NEAR(a.mesh.rings.front().arc_length, 0.5, 1e-12);
  EXPECT_NEAR(a.ureter->section.outer_extent(), 0.3, 1e-12);
  EXPECT_NEAR(a.quality.total_volume / (sampled_wall_area(*a.ureter) * 2.0), 1.0, 1e-10);
  EXPECT_FALSE(a.ib_points_h);

  // A scene names the line relative to its folder, as configs/*.yaml name the shipped one.
  const fs::path dir = temp_path("_scene");
  fs::create_directories(dir / "geometry");
  fs::copy_file(default_line_file(), dir / "geometry/centerline_default.csv",
                fs::copy_options::overwrite_existing);
  const fs::path scene = dir / "ureter.yaml";
  {
    std::ofstream f(scene);
    f << "time: {end: 1 ms}\nsolid:\n  threads: 1\n  mesh: {generate: ureter, centerline: "
         "geometry/centerline_default.csv, around: 24, layers: 3}\n  material: {model: linear, "
         "young: 5 kPa, poisson: 0.35, density: 1 g/cm3, damping: 0.2 P}\n  ib_points: {h: 0.036 "
         "cm}\n";
  }
  const Scene loaded = Scene::load(scene, {});
  const SolidSetup b = read_solid_setup(loaded, loaded.root());
  fs::remove_all(dir);
  EXPECT_EQ(b.ureter->resolution, "mesh4");
  EXPECT_EQ(b.mesh.num_nodes(), 34 * 24 * 3);
  ASSERT_TRUE(b.ib_points_h);
  EXPECT_DOUBLE_EQ(*b.ib_points_h, 0.036);
}

TEST(MeshUreterScene, BadKeysNameThemselves) {
  expect_input_error(
      [] {
        setup_of(
            "{generate: ureter, centerline: straight, length: 3 cm, "
            "resolution: mesh7}");
      },
      {"solid.mesh.resolution", "mesh7", "mesh4"});
  expect_input_error(
      [] {
        setup_of(
            "{generate: ureter, centerline: straight, length: 3 cm, "
            "segment: [1 cm, 4 cm]}");
      },
      {"solid.mesh.segment", "[1, 4] cm", "0 <= s0 < s1 <= 3 cm"});
  expect_input_error([] { setup_of("{generate: ureter, length: 3 cm}"); },
                     {"solid.mesh.centerline", "required", "straight"});
  expect_input_error(
      [] { setup_of("{generate: ureter, centerline: straight, length: 3 cm, around: 2}"); },
      {"solid.mesh.around", "3 or more"});
  expect_input_error(
      [] {
        setup_of("{generate: ureter, centerline: straight, length: 3 cm, element_size: 0 cm}");
      },
      {"solid.mesh.element_size", "> 0 cm"});
  expect_input_error([] { setup_of("{generate: ureter, centerline: straight}"); },
                     {"solid.mesh.length"});
  expect_input_error(
      [] { setup_of("{generate: ureter, centerline: straight, length: 3 cm, lenght: 1 cm}"); },
      {"lenght", "length"});
  const fs::path bend = write_tight_bend(temp_path(".csv"));
  expect_input_error(
      [&] { setup_of("{generate: ureter, centerline: " + bend.string() + "}"); },
      {"solid.mesh.centerline", bend.string(), "at arc length 2.", "outer radius 0.25 cm"});
  fs::remove(bend);
  expect_input_error(
      [] {
        setup_of(
            "{generate: tube, inner_radius: 0.2 cm, outer_radius: 0.3 cm, length: 1 cm, "
            "around: 8, through: 1, along: 2}",
            "  ib_points: {h: 0}\n");
      },
      {"solid.ib_points.h", "> 0 cm"});
}

TEST(MeshUreterIb, AreasTileTheStraightLumenAndEdgesStayWithinH) {
  // Between two rings of a straight line the lumen quads are planar trapezoids: the sub-triangles
  // tile them exactly.
  const TetMesh m = generate_ureter(straight_spec(6.0, 0.0, 6.0));
  const double lumen = face_set_area(m, "lumen");
  for (const double h : {0.036, 0.02, 0.016}) {
    const geometry::IbPointSet p = lumen_ib_points(m, h);
    EXPECT_NEAR(p.stats.total_area / lumen, 1.0, 1e-10) << h;
    double sum = 0;
    for (double a : p.area)
      sum += a;
    EXPECT_NEAR(sum / lumen, 1.0, 1e-10) << h;
    EXPECT_EQ(p.stats.above_h, 0) << h;
    EXPECT_LE(p.stats.max_edge, h * (1 + 1e-12)) << h;
    EXPECT_EQ(p.node_count, 10 * 30);
  }
  // Every edge within [h / 2, h] at h = 0.016 cm. At the thesis's 0.036 cm the lower bound fails
  // (reported in the stats, not hidden): the 30-point star's flank edges are 0.032 cm wide, and
  // the diagonal rule then shortens the ring gap's sub-rows below h / 2 for every column.
  const geometry::IbPointSet fine = lumen_ib_points(m, 0.016);
  EXPECT_EQ(fine.stats.below_half_h, 0);
  EXPECT_GE(fine.stats.min_edge, 0.008);
  const geometry::IbPointSet coarse = lumen_ib_points(m, 0.036);
  EXPECT_GT(coarse.stats.below_half_h, 0);
  EXPECT_EQ(coarse.stats.short_parent_edges, 0);
  // Sampled at equal lumen arc length, the columns are all 0.026 cm: then the thesis's h fits
  // too (sub-rows of 0.024 cm, diagonals of 0.0355 cm).
  UreterMeshSpec even = straight_spec(6.0, 0.0, 6.0);
  const auto star = geometry::CrossSection::star();
  even.section =
      geometry::CrossSection(star.inner(), star.outer(), geometry::Sampling::lumen_arc_length);
  const TetMesh me = generate_ureter(even);
  const geometry::IbPointSet p = lumen_ib_points(me, 0.036);
  EXPECT_EQ(p.stats.below_half_h, 0);
  EXPECT_EQ(p.stats.above_h, 0);
  EXPECT_GE(p.stats.min_edge, 0.018 * (1 - 1e-12));
  EXPECT_NEAR(p.stats.total_area / face_set_area(me, "lumen"), 1.0, 1e-10);
}

TEST(MeshUreterIb, OutputsWriteTheMeshThePointsAndTheirFigures) {
  SolidSetup setup;
  setup.ureter = straight_spec(6.0, 0.0, 6.0);
  setup.mesh_kind = "ureter";
  setup.mesh_source = "generated ureter";
  setup.ib_points_h = 0.036;
  const TetMesh m = generate_ureter(*setup.ureter);
  const fs::path dir = temp_path("_out");
  fs::create_directories(dir);
  Summary summary("t");
  write_mesh_outputs(dir, setup, m, summary);
  EXPECT_TRUE(fs::exists(dir / "mesh.msh"));
  EXPECT_TRUE(fs::exists(dir / "ib_points.xdmf"));
  EXPECT_TRUE(fs::exists(dir / "ib_points.h5"));
  const TetMesh r = read_gmsh(dir / "mesh.msh");
  EXPECT_EQ(r.rings.size(), m.rings.size());
  const YAML::Node& y = summary.yaml();
  EXPECT_EQ(y["resolution"]["solid_nodes_per_section"].as<long>(), 60);
  EXPECT_EQ(y["resolution"]["table_4_1_nodes_per_section"].as<long>(), 61);
  EXPECT_EQ(y["resolution"]["ib_points"].as<long>(), lumen_ib_points(m, 0.036).size());
  EXPECT_NEAR(
      y["ib_points"]["total_area_cm2"].as<double>() / y["ib_points"]["lumen_area_cm2"].as<double>(),
      1.0, 1e-10);
  EXPECT_EQ(y["files"]["mesh"].as<std::string>(), "mesh.msh");
  std::ifstream xdmf(dir / "ib_points.xdmf");
  const std::string text((std::istreambuf_iterator<char>(xdmf)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("Polyvertex"), std::string::npos);
  EXPECT_NE(text.find("\"area\""), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace urosim::solid
