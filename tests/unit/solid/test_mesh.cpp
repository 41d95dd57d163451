// Tube generator, Gmsh MSH 4.1 reader/writer and mesh checks (solid/mesh.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "solid/mesh.hpp"

namespace urosim::solid {
namespace {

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
/// Area-weighted normal of a triangle: half the cross product of its edges.
P3 area_normal(const TetMesh& m, const std::array<int, 3>& f) {
  const P3 c = cross(sub(node(m, f[1]), node(m, f[0])), sub(node(m, f[2]), node(m, f[0])));
  return {0.5 * c[0], 0.5 * c[1], 0.5 * c[2]};
}
double volume(const TetMesh& m, const std::array<int, 4>& t) {
  const P3 a = node(m, t[0]);
  return dot(sub(node(m, t[1]), a), cross(sub(node(m, t[2]), a), sub(node(m, t[3]), a))) / 6.0;
}

std::filesystem::path temp_file(const std::string& suffix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::filesystem::temp_directory_path() /
         (std::string("urosim_") + info->test_suite_name() + "_" + info->name() + suffix);
}

void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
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
      EXPECT_NE(msg.find(frag), std::string::npos) << msg;
  }
}

TubeSpec small_tube() {
  TubeSpec s;
  s.inner_radius = 0.2;
  s.outer_radius = 0.35;
  s.length = 1.5;
  s.around = 8;
  s.through = 2;
  s.along = 5;
  return s;
}

double polygon_annulus_volume(const TubeSpec& s) {
  return s.around * std::sin(2 * std::numbers::pi / s.around) / 2 *
         (s.outer_radius * s.outer_radius - s.inner_radius * s.inner_radius) * s.length;
}

TEST(MeshTube, Counts) {
  const TubeSpec s = small_tube();
  const TetMesh m = generate_tube(s);
  EXPECT_EQ(m.num_nodes(), s.around * (s.through + 1) * (s.along + 1));
  EXPECT_EQ(m.num_tets(), 6 * s.around * s.through * s.along);
  EXPECT_EQ(m.node_sets.at("inner").size(), size_t(s.around * (s.along + 1)));
  EXPECT_EQ(m.node_sets.at("outer").size(), size_t(s.around * (s.along + 1)));
  EXPECT_EQ(m.node_sets.at("end_lo").size(), size_t(s.around * (s.through + 1)));
  EXPECT_EQ(m.node_sets.at("end_hi").size(), size_t(s.around * (s.through + 1)));
  EXPECT_EQ(m.node_sets.at("all").size(), size_t(m.num_nodes()));
  for (int n : m.node_sets.at("inner")) {
    const P3 p = node(m, n);
    EXPECT_NEAR(std::hypot(p[0], p[1]), s.inner_radius, 1e-14);
  }
  for (int n : m.node_sets.at("end_hi"))
    EXPECT_DOUBLE_EQ(node(m, n)[2], s.length);
  for (const auto& [name, nodes] : m.node_sets)
    EXPECT_TRUE(std::is_sorted(nodes.begin(), nodes.end())) << name;
}

TEST(MeshTube, VolumeIsThePolygonAnnulusAndConverges) {
  TubeSpec s = small_tube();
  const double exact = std::numbers::pi *
                       (s.outer_radius * s.outer_radius - s.inner_radius * s.inner_radius) *
                       s.length;
  double previous_error = 1e300;
  for (int around : {8, 16, 32, 64}) {
    s.around = around;
    const MeshQuality q = check_mesh(generate_tube(s), "generated tube");
    EXPECT_NEAR(q.total_volume / polygon_annulus_volume(s), 1.0, 1e-12) << around;
    const double error = std::abs(q.total_volume - exact) / exact;
    EXPECT_LT(error, previous_error / 3.9) << around;  // polygon error ~ (2 pi / around)^2 / 6
    previous_error = error;
  }
  EXPECT_LT(previous_error, 2e-3);
}

TEST(MeshTube, AllVolumesPositiveAndQualitySane) {
  for (int around : {3, 4, 8, 32}) {
    TubeSpec s = small_tube();
    s.around = around;
    s.through = 1;
    const TetMesh m = generate_tube(s);
    for (const auto& t : m.tets)
      EXPECT_GT(volume(m, t), 0.0);
    const MeshQuality q = check_mesh(m, "generated tube");
    EXPECT_GT(q.min_altitude, 0.0);
    EXPECT_GT(q.min_dihedral_deg, 0.0);
    EXPECT_LT(q.min_dihedral_deg, 70.53);  // the regular tetrahedron's dihedral is the maximum
    EXPECT_GT(q.max_aspect_ratio, 1.0);
  }
}

TEST(MeshTube, BoundaryFacesArePartitionedByTheFaceSets) {
  const TubeSpec s = small_tube();
  const TetMesh m = generate_tube(s);
  const auto boundary = boundary_faces(m);
  EXPECT_EQ(boundary.size(), size_t(2 * s.around * s.along * 2 + 2 * s.around * s.through * 2));
  std::map<std::array<int, 3>, int> owner;  // oriented triangle -> number of sets holding it
  for (const auto& [name, faces] : m.face_sets)
    for (const auto& f : faces)
      ++owner[f];
  EXPECT_EQ(owner.size(), boundary.size());
  for (const auto& f : boundary)
    EXPECT_EQ(owner[f], 1);  // same orientation, one set each
  EXPECT_EQ(m.face_sets.at("inner").size(), size_t(2 * s.around * s.along));
  EXPECT_EQ(m.face_sets.at("end_lo").size(), size_t(2 * s.around * s.through));

  // Outward: inner faces point at the axis, outer away from it, the ends along -z and +z.
  for (const auto& f : m.face_sets.at("inner")) {
    const P3 n = area_normal(m, f), c = node(m, f[0]);
    EXPECT_LT(n[0] * c[0] + n[1] * c[1], 0.0);
  }
  for (const auto& f : m.face_sets.at("outer")) {
    const P3 n = area_normal(m, f), c = node(m, f[0]);
    EXPECT_GT(n[0] * c[0] + n[1] * c[1], 0.0);
  }
  for (const auto& f : m.face_sets.at("end_lo"))
    EXPECT_LT(area_normal(m, f)[2], 0.0);
  for (const auto& f : m.face_sets.at("end_hi"))
    EXPECT_GT(area_normal(m, f)[2], 0.0);
}

TEST(MeshTube, BoundaryIsClosedAndSatisfiesTheDivergenceTheorem) {
  const TubeSpec s = small_tube();
  const TetMesh m = generate_tube(s);
  P3 sum = {0, 0, 0};
  double area = 0, flux = 0;
  for (const auto& [name, faces] : m.face_sets)
    for (const auto& f : faces) {
      const P3 n = area_normal(m, f);
      for (int c = 0; c < 3; ++c)
        sum[c] += n[c];
      area += std::sqrt(dot(n, n));
      flux += dot(node(m, f[0]), n) / 3.0;  // x . n is constant on a flat face
    }
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(sum[c], 0.0, 1e-12 * area);
  EXPECT_NEAR(flux / polygon_annulus_volume(s), 1.0, 1e-12);
}

TEST(MeshTube, KuhnSplitIsConforming) {
  for (int around : {3, 7}) {
    TubeSpec s = small_tube();
    s.around = around;
    const TetMesh m = generate_tube(s);
    // Outward faces of every tet: an interior face must show up exactly twice, once with each
    // orientation (the two neighbours see it from opposite sides).
    std::map<std::array<int, 3>, std::vector<std::array<int, 3>>> seen;
    for (const auto& t : m.tets) {
      const std::array<std::array<int, 3>, 4> faces = {
          {{t[0], t[2], t[1]}, {t[0], t[1], t[3]}, {t[0], t[3], t[2]}, {t[1], t[2], t[3]}}};
      for (const auto& f : faces) {
        auto key = f;
        std::sort(key.begin(), key.end());
        seen[key].push_back(f);
      }
    }
    size_t once = 0;
    for (const auto& [key, views] : seen) {
      ASSERT_LE(views.size(), 2u);
      if (views.size() == 1) {
        ++once;
        continue;
      }
      const auto& a = views[0];
      const auto& b = views[1];
      // Opposite orientation: b is a cyclic rotation of a reversed.
      const std::array<int, 3> r = {a[0], a[2], a[1]};
      const bool opposite = b == r || b == std::array<int, 3>{r[1], r[2], r[0]} ||
                            b == std::array<int, 3>{r[2], r[0], r[1]};
      EXPECT_TRUE(opposite);
    }
    EXPECT_EQ(once, boundary_faces(m).size());
    EXPECT_EQ(once, size_t(2 * around * s.along * 2 + 2 * around * s.through * 2));
  }
}

TEST(MeshTube, RejectsBadSpecs) {
  TubeSpec s = small_tube();
  s.outer_radius = s.inner_radius;
  expect_input_error([&] { generate_tube(s); }, {"outer_radius", "accepted"});
  s = small_tube();
  s.around = 2;
  expect_input_error([&] { generate_tube(s); }, {"around = 2", "accepted: 3 or more"});
}

TEST(MeshCheck, QualityOfTheCornerTetrahedron) {
  TetMesh m;
  m.x = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  m.tets = {{0, 1, 2, 3}};
  const MeshQuality q = check_mesh(m, "corner");
  EXPECT_NEAR(q.total_volume, 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(q.min_altitude, 1.0 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(q.min_dihedral_deg, std::acos(1.0 / std::sqrt(3.0)) * 180 / std::numbers::pi, 1e-12);
  EXPECT_NEAR(q.max_aspect_ratio, std::sqrt(6.0), 1e-14);
  EXPECT_EQ(boundary_faces(m).size(), 4u);
}

TEST(MeshCheck, InvertedTetrahedronIsNamed) {
  TetMesh m = generate_tube(small_tube());
  auto& t = m.tets[16];
  std::swap(t[1], t[2]);
  const double v = volume(m, t);
  ASSERT_LT(v, 0.0);
  expect_input_error(
      [&] { check_mesh(m, "generated tube"); },
      {cat("generated tube: tetrahedron 17 (nodes ", t[0] + 1, " ", t[1] + 1, " ", t[2] + 1, " ",
           t[3] + 1, ") is inverted (volume ", v,
           " cm3); accepted: positive volumes, check the node ordering of the mesh")});
  // Outward is geometric: the inverted element's boundary faces still point out of the solid.
  const auto boundary = boundary_faces(m);
  double flux = 0;
  for (const auto& f : boundary)
    flux += dot(node(m, f[0]), area_normal(m, f)) / 3.0;
  EXPECT_NEAR(flux / polygon_annulus_volume(small_tube()), 1.0, 1e-12);
}

TEST(MeshCheck, DegenerateTetrahedronIsNamed) {
  TetMesh m;
  m.x = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 0, 1};
  m.tets = {{0, 1, 2, 4}, {0, 1, 3, 2}};  // the second is flat in z = 0
  expect_input_error([&] { check_mesh(m, "flat.msh"); },
                     {"flat.msh: tetrahedron 2 (nodes 1 2 4 3) is degenerate", "accepted"});
}

TEST(MeshGmsh, AsciiRoundTrip) {
  TubeSpec s = small_tube();
  s.inner_radius = 0.1 / 3.0;  // coordinates without a short decimal form
  const TetMesh m = generate_tube(s);
  const auto file = temp_file(".msh");
  write_gmsh(file, m);
  const TetMesh r = read_gmsh(file);
  EXPECT_EQ(r.x, m.x);  // bit for bit
  EXPECT_EQ(r.tets, m.tets);
  EXPECT_EQ(r.face_sets, m.face_sets);
  for (const char* name : {"inner", "outer", "end_lo", "end_hi"})
    EXPECT_EQ(r.node_sets.at(name), m.node_sets.at(name)) << name;
  EXPECT_EQ(r.node_sets.at("solid"), m.node_sets.at("all"));
  EXPECT_EQ(r.node_sets.count("all"), 0u);  // a node set without faces is not written
  std::filesystem::remove(file);
}

/// A unit cube of 6 tetrahedra in binary MSH 4.1, written field by field as Gmsh does, with
/// non-contiguous node tags in two blocks, a physical surface (bottom, z = 0) whose triangles
/// are given in both windings, a physical volume and a physical point.
void write_binary_cube(const std::filesystem::path& file, std::vector<std::array<int, 4>>& tets) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(file.string().c_str(), "wb"),
                                                    &std::fclose);
  ASSERT_TRUE(f);
  auto text = [&](const char* s) { std::fwrite(s, 1, std::strlen(s), f.get()); };
  auto i32 = [&](int32_t v) { std::fwrite(&v, sizeof v, 1, f.get()); };
  auto u64 = [&](uint64_t v) { std::fwrite(&v, sizeof v, 1, f.get()); };
  auto f64 = [&](double v) { std::fwrite(&v, sizeof v, 1, f.get()); };
  auto corner = [](int c) { return P3{double(c & 1), double((c >> 1) & 1), double((c >> 2) & 1)}; };
  auto tag = [](int c) -> uint64_t { return 90 - 10 * c; };

  text("$MeshFormat\n4.1 1 8\n");
  i32(1);
  text("\n$EndMeshFormat\n");
  text("$PhysicalNames\n3\n0 3 \"apex\"\n2 1 \"bottom\"\n3 2 \"body\"\n$EndPhysicalNames\n");
  text("$Entities\n");
  u64(1), u64(0), u64(1), u64(1);
  i32(1), f64(1), f64(1), f64(1), u64(1), i32(3);  // point 1 -> "apex"
  i32(1);                                          // surface 1 -> "bottom"
  for (double v : {0., 0., 0., 1., 1., 0.})
    f64(v);
  u64(1), i32(1), u64(0);
  i32(1);  // volume 1 -> "body"
  for (double v : {0., 0., 0., 1., 1., 1.})
    f64(v);
  u64(1), i32(2), u64(1), i32(1);
  text("\n$EndEntities\n");

  text("$Nodes\n");
  u64(2), u64(8), u64(tag(7)), u64(tag(0));
  i32(3), i32(1), i32(0), u64(7);
  for (int c = 0; c < 7; ++c)
    u64(tag(c));
  for (int c = 0; c < 7; ++c)
    for (double v : corner(c))
      f64(v);
  i32(0), i32(1), i32(0), u64(1);
  u64(tag(7));
  for (double v : corner(7))
    f64(v);
  text("\n$EndNodes\n");

  tets.clear();
  static constexpr int kOrder[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                       {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& o : kOrder) {
    std::array<int, 4> t = {0, 1 << o[0], (1 << o[0]) | (1 << o[1]), 7};
    TetMesh probe;
    for (int c = 0; c < 8; ++c)
      for (double v : corner(c))
        probe.x.push_back(v);
    if (volume(probe, t) < 0) std::swap(t[1], t[2]);
    tets.push_back(t);
  }
  text("$Elements\n");
  u64(3), u64(9), u64(1), u64(9);
  i32(0), i32(1), i32(15), u64(1);
  u64(1), u64(tag(7));
  i32(2), i32(1), i32(2), u64(2);
  u64(2), u64(tag(0)), u64(tag(1)), u64(tag(3));  // normal +z: into the cube
  u64(3), u64(tag(0)), u64(tag(3)), u64(tag(2));  // normal -z: already outward
  i32(3), i32(1), i32(4), u64(6);
  uint64_t element = 4;
  for (const auto& t : tets) {
    u64(element++);
    for (int c : t)
      u64(tag(c));
  }
  text("\n$EndElements\n");
}

TEST(MeshGmsh, BinaryCube) {
  const auto file = temp_file(".msh");
  std::vector<std::array<int, 4>> tets;
  write_binary_cube(file, tets);
  const TetMesh m = read_gmsh(file);
  ASSERT_EQ(m.num_nodes(), 8);
  for (int c = 0; c < 8; ++c)
    EXPECT_EQ(node(m, c), (P3{double(c & 1), double((c >> 1) & 1), double((c >> 2) & 1)}));
  EXPECT_EQ(m.tets, tets);
  EXPECT_NEAR(check_mesh(m, file.string()).total_volume, 1.0, 1e-15);
  ASSERT_EQ(m.face_sets.size(), 1u);
  const auto& bottom = m.face_sets.at("bottom");
  ASSERT_EQ(bottom.size(), 2u);
  for (const auto& f : bottom) {
    const P3 n = area_normal(m, f);
    EXPECT_NEAR(n[2], -0.5, 1e-15);
  }
  EXPECT_EQ(m.node_sets.at("bottom"), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(m.node_sets.at("body"), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(m.node_sets.at("apex"), (std::vector<int>{7}));
  std::filesystem::remove(file);
}

TEST(MeshGmsh, ReadsFilesWrittenByGmsh) {
  // Gmsh's own output (data/gmsh_tube.geo says how it was made): the same tube in ASCII and
  // in binary with every entity saved, so points, lines and an ungrouped surface are skipped.
  const std::filesystem::path dir = UROSIM_SOURCE_DIR "/tests/unit/solid/data";
  const TetMesh a = read_gmsh(dir / "gmsh_tube_ascii.msh");
  const TetMesh b = read_gmsh(dir / "gmsh_tube_binary.msh");
  ASSERT_EQ(a.num_nodes(), b.num_nodes());
  for (size_t i = 0; i < a.x.size(); ++i)
    EXPECT_NEAR(a.x[i], b.x[i], 1e-15);  // ASCII: %.16g
  EXPECT_EQ(a.tets, b.tets);
  EXPECT_EQ(a.face_sets, b.face_sets);
  EXPECT_EQ(a.node_sets, b.node_sets);
  EXPECT_EQ(a.num_tets(), 256);

  const MeshQuality q = check_mesh(a, "gmsh_tube_ascii.msh");
  const double annulus = std::numbers::pi * (0.3 * 0.3 - 0.2 * 0.2) * 1.0;
  EXPECT_NEAR(q.total_volume / annulus, 1.0, 0.06);  // a coarse polygonal approximation
  EXPECT_EQ(a.face_sets.size(), 3u);                 // end_lo, end_hi, inner; outer has no group
  EXPECT_EQ(a.node_sets.at("wall").size(), size_t(a.num_nodes()));
  for (const auto& f : a.face_sets.at("end_lo"))
    EXPECT_LT(area_normal(a, f)[2], 0.0);
  for (const auto& f : a.face_sets.at("end_hi"))
    EXPECT_GT(area_normal(a, f)[2], 0.0);
  for (const auto& f : a.face_sets.at("inner")) {
    const P3 n = area_normal(a, f), c = node(a, f[0]);
    EXPECT_LT(n[0] * c[0] + n[1] * c[1], 0.0);  // into the lumen, out of the wall
  }
  // Every group triangle is one of the mesh's outward boundary faces, in the same winding.
  const auto boundary = boundary_faces(a);
  const std::set<std::array<int, 3>> outward(boundary.begin(), boundary.end());
  for (const auto& [name, faces] : a.face_sets)
    for (auto f : faces) {
      bool found = false;
      for (int k = 0; k < 3; ++k) {  // any cyclic rotation is the same oriented triangle
        found = found || outward.count(f) > 0;
        std::rotate(f.begin(), f.begin() + 1, f.end());
      }
      EXPECT_TRUE(found) << name;
    }
}

TEST(MeshGmsh, InvertedTetrahedronIsKeptAndNamed) {
  TetMesh m = generate_tube(small_tube());
  std::swap(m.tets[16][0], m.tets[16][3]);
  const auto file = temp_file(".msh");
  write_gmsh(file, m);
  const TetMesh r = read_gmsh(file);
  EXPECT_EQ(r.tets[16], m.tets[16]);
  const auto& t = m.tets[16];
  expect_input_error([&] { check_mesh(r, file.string()); },
                     {cat(file.string(), ": tetrahedron 17 (nodes ", t[0] + 1, " ", t[1] + 1, " ",
                          t[2] + 1, " ", t[3] + 1, ") is inverted"),
                      "accepted: positive volumes"});
  std::filesystem::remove(file);
}

TEST(MeshGmsh, OldVersionIsRejected) {
  const auto file = temp_file(".msh");
  write_text(file,
             "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n"
             "4 0 0 1\n$EndNodes\n$Elements\n1\n1 4 2 0 1 1 2 3 4\n$EndElements\n");
  expect_input_error([&] { read_gmsh(file); },
                     {file.string(), "version 2.2",
                      "accepted: 4.1 ASCII or binary; re-export with Gmsh -format msh41"});
  std::filesystem::remove(file);
}

TEST(MeshGmsh, MissingFileNoTetsAndUndefinedNodes) {
  const auto missing = temp_file(".does_not_exist.msh");
  expect_input_error([&] { read_gmsh(missing); }, {missing.string(), "cannot open"});

  const std::string head =
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 4 1 4\n2 1 0 4\n"
      "1\n2\n3\n4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n$EndNodes\n";
  const auto file = temp_file(".msh");
  write_text(file, head + "$Elements\n1 1 1 1\n2 1 2 1\n1 1 2 3\n$EndElements\n");
  expect_input_error([&] { read_gmsh(file); }, {file.string(), "no tetrahedra"});

  write_text(file, head + "$Elements\n1 1 1 1\n3 1 4 1\n1 1 2 3 99\n$EndElements\n");
  expect_input_error([&] { read_gmsh(file); }, {file.string(), "element 1", "node 99"});

  write_text(file, head + "$Elements\n1 1 1 1\n3 1 4 1\n7 4 2 3 1\n$EndElements\n");
  const TetMesh ok = read_gmsh(file);
  EXPECT_EQ(ok.tets, (std::vector<std::array<int, 4>>{{3, 1, 2, 0}}));
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace urosim::solid
