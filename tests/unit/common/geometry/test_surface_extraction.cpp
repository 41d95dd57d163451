// Boundary faces of a tetrahedral mesh by face hashing, their outward orientation, and their split
// into lumen, outer and end groups (issue 3, acceptance 5).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <set>
#include <vector>

#include "common/error.hpp"
#include "common/geometry/ib_points.hpp"
#include "common/geometry/surface_extraction.hpp"

namespace urosim::geometry {
namespace {

using Vec3 = Eigen::Vector3d;

Vec3 at(const std::vector<double>& x, int n) {
  return {x[3 * n], x[3 * n + 1], x[3 * n + 2]};
}

// A thick tube of structured hexahedra in (around, through, along), each split into 6 tetrahedra
// along the Kuhn paths from corner 000 to corner 111 (conforming, also across the periodic seam),
// with the nodes jittered so that no face is special.
struct Tube {
  int around, through, along;
  std::vector<double> x;
  std::vector<std::array<int, 4>> tets;
  std::vector<int> inner, outer, end_lo, end_hi;
  double ri = 0.2, ro = 0.3, length = 2.0;

  int id(int i, int k, int l) const { return (l * (through + 1) + k) * around + i % around; }

  Tube(int n_around, int n_through, int n_along)
      : around(n_around), through(n_through), along(n_along) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> jitter(-0.15, 0.15);
    for (int l = 0; l <= along; ++l)
      for (int k = 0; k <= through; ++k)
        for (int i = 0; i < around; ++i) {
          const double dth = 2 * std::numbers::pi / around, dr = (ro - ri) / through;
          const double dz = length / along;
          // Jitter only inside the ranges, so the surfaces stay r = ri, r = ro, z = 0, z = L.
          const double th = dth * (i + jitter(rng));
          const double r = ri + dr * (k + ((k > 0 && k < through) ? jitter(rng) : 0.0));
          const double z = dz * (l + ((l > 0 && l < along) ? jitter(rng) : 0.0));
          x.insert(x.end(), {r * std::cos(th), r * std::sin(th), z});
          const int n = id(i, k, l);
          if (k == 0) inner.push_back(n);
          if (k == through) outer.push_back(n);
          if (l == 0) end_lo.push_back(n);
          if (l == along) end_hi.push_back(n);
        }
    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (int l = 0; l < along; ++l)
      for (int k = 0; k < through; ++k)
        for (int i = 0; i < around; ++i)
          for (const auto& p : perms) {
            std::array<int, 3> c = {0, 0, 0};
            std::array<int, 4> t;
            t[0] = id(i, k, l);
            for (int s = 0; s < 3; ++s) {
              c[p[s]] = 1;
              t[s + 1] = id(i + c[0], k + c[1], l + c[2]);
            }
            tets.push_back(t);
          }
  }
};

double tet_volume(const std::vector<double>& x, const std::array<int, 4>& t) {
  const Vec3 a = at(x, t[0]);
  return std::abs((at(x, t[1]) - a).cross(at(x, t[2]) - a).dot(at(x, t[3]) - a)) / 6.0;
}

// Divergence theorem with div x = 3: V = (1/3) sum over faces of x . n A, exact for flat faces
// (x . n is constant on a plane), and only with every face turned outward.
double enclosed_volume(const std::vector<double>& x, const std::vector<std::array<int, 3>>& faces) {
  double v = 0;
  for (const auto& f : faces) {
    const Vec3 a = at(x, f[0]), b = at(x, f[1]), c = at(x, f[2]);
    const Vec3 n_area = 0.5 * (b - a).cross(c - a);
    v += ((a + b + c) / 3.0).dot(n_area) / 3.0;
  }
  return v;
}

double mesh_volume(const std::vector<double>& x, const std::vector<std::array<int, 4>>& tets) {
  double v = 0;
  for (const auto& t : tets)
    v += tet_volume(x, t);
  return v;
}

TEST(SurfaceExtraction, SingleTetrahedronHasFourOutwardFaces) {
  const std::vector<double> x = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (const std::array<int, 4> t : {std::array{0, 1, 2, 3}, std::array{0, 2, 1, 3}}) {
    const std::vector<std::array<int, 4>> tets = {t};
    const BoundaryFaces b = extract_boundary_faces(tets, x);
    ASSERT_EQ(b.faces.size(), 4u);
    Vec3 sum = Vec3::Zero();
    for (const auto& f : b.faces) {
      const Vec3 a = at(x, f[0]);
      sum += (at(x, f[1]) - a).cross(at(x, f[2]) - a);
    }
    EXPECT_LT(sum.norm(), 1e-15);  // a closed surface's area vectors sum to zero
    EXPECT_NEAR(enclosed_volume(x, b.faces), 1.0 / 6.0, 1e-15);
  }
}

TEST(SurfaceExtraction, TubeHasTheExpectedFacesAllOutward) {
  const Tube tube(24, 3, 10);
  const BoundaryFaces b = extract_boundary_faces(tube.tets, tube.x);
  // Inner and outer walls: 2 triangles per quad, around x along; ends: around x through each.
  const std::size_t wall = 2 * tube.around * tube.along, end = 2 * tube.around * tube.through;
  EXPECT_EQ(b.faces.size(), 2 * wall + 2 * end);
  ASSERT_EQ(b.tet.size(), b.faces.size());

  const double v_mesh = mesh_volume(tube.x, tube.tets);
  const double v_faces = enclosed_volume(tube.x, b.faces);
  std::printf("[ measured ] tube volume: faces %.15g, tetrahedra %.15g, relative difference %.2e\n",
              v_faces, v_mesh, std::abs(v_faces - v_mesh) / v_mesh);
  EXPECT_NEAR(v_faces / v_mesh, 1.0, 1e-12);

  // Each face also points away from its own tetrahedron's fourth node.
  for (std::size_t f = 0; f < b.faces.size(); ++f) {
    const auto& face = b.faces[f];
    const auto& t = tube.tets[b.tet[f]];
    int fourth = -1;
    for (const int n : t)
      if (std::find(face.begin(), face.end(), n) == face.end()) fourth = n;
    ASSERT_GE(fourth, 0);
    const Vec3 a = at(tube.x, face[0]);
    const Vec3 n = (at(tube.x, face[1]) - a).cross(at(tube.x, face[2]) - a);
    EXPECT_LT(n.dot(at(tube.x, fourth) - a), 0) << "face " << f;
  }
}

TEST(SurfaceExtraction, NodeSetsSplitLumenOuterAndEnds) {
  const Tube tube(20, 2, 8);
  const BoundaryFaces b = extract_boundary_faces(tube.tets, tube.x);
  const std::vector<std::vector<int>> sets = {tube.inner, tube.outer, tube.end_lo, tube.end_hi};
  const FaceGroups g = classify_faces_by_node_sets(b.faces, tube.x.size() / 3, sets);
  const std::size_t wall = 2 * tube.around * tube.along, end = 2 * tube.around * tube.through;
  EXPECT_EQ(g.faces[0].size(), wall);
  EXPECT_EQ(g.faces[1].size(), wall);
  EXPECT_EQ(g.faces[2].size(), end);
  EXPECT_EQ(g.faces[3].size(), end);
  EXPECT_TRUE(g.unassigned.empty());
  EXPECT_EQ(g.ambiguous, 0);

  // The orientation seen from the geometry: lumen normals point to the axis, outer ones away,
  // end ones along -z and +z.
  for (std::size_t f = 0; f < b.faces.size(); ++f) {
    const auto& face = b.faces[f];
    const Vec3 a = at(tube.x, face[0]), c = (a + at(tube.x, face[1]) + at(tube.x, face[2])) / 3;
    const Vec3 n = (at(tube.x, face[1]) - a).cross(at(tube.x, face[2]) - a).normalized();
    const Vec3 radial = Vec3(c[0], c[1], 0).normalized();
    switch (g.group[f]) {
      case 0:
        EXPECT_LT(n.dot(radial), -0.9);
        break;
      case 1:
        EXPECT_GT(n.dot(radial), 0.9);
        break;
      case 2:
        EXPECT_NEAR(n[2], -1.0, 1e-12);
        break;
      case 3:
        EXPECT_NEAR(n[2], 1.0, 1e-12);
        break;
      default:
        ADD_FAILURE() << "face " << f << " in no group";
    }
  }

  // A caller's rule gives the same split.
  const FaceGroups by_rule = classify_faces(b.faces, 4, [&](const std::array<int, 3>& face) {
    const Vec3 c = (at(tube.x, face[0]) + at(tube.x, face[1]) + at(tube.x, face[2])) / 3;
    if (c[2] < 1e-12) return 2;
    if (c[2] > tube.length - 1e-12) return 3;
    return std::hypot(c[0], c[1]) < 0.5 * (tube.ri + tube.ro) ? 0 : 1;
  });
  EXPECT_EQ(by_rule.group, g.group);
}

TEST(SurfaceExtraction, ResultDoesNotDependOnElementOrderOrOrientation) {
  const Tube tube(16, 2, 5);
  const BoundaryFaces ref = extract_boundary_faces(tube.tets, tube.x);
  std::vector<std::array<int, 4>> shuffled = tube.tets;
  std::mt19937 rng(3);
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  for (auto& t : shuffled) {  // any node order, either handedness
    std::shuffle(t.begin(), t.end(), rng);
  }
  const BoundaryFaces b = extract_boundary_faces(shuffled, tube.x);
  auto sorted_set = [](const std::vector<std::array<int, 3>>& faces) {
    std::set<std::array<int, 3>> s;
    for (auto f : faces) {
      std::sort(f.begin(), f.end());
      s.insert(f);
    }
    return s;
  };
  EXPECT_EQ(sorted_set(b.faces), sorted_set(ref.faces));
  EXPECT_NEAR(enclosed_volume(tube.x, b.faces) / mesh_volume(tube.x, tube.tets), 1.0, 1e-12);
  // Same input, same output: the order is the input's, not the hash table's.
  EXPECT_EQ(extract_boundary_faces(shuffled, tube.x).faces, b.faces);
}

TEST(SurfaceExtraction, BadMeshesAreRefusedWithTheElementNamed) {
  const std::vector<double> x = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1, -1, -1, -1};
  auto message = [&](std::vector<std::array<int, 4>> tets) -> std::string {
    try {
      extract_boundary_faces(tets, x);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message({{0, 1, 2, 9}}).find("tetrahedron 0 names node 9"), std::string::npos);
  EXPECT_NE(message({{0, 1, 2, 3}, {0, 1, 1, 3}}).find("tetrahedron 1 repeats node 1"),
            std::string::npos);
  // Three tetrahedra on the face (0, 1, 2).
  EXPECT_NE(message({{0, 1, 2, 3}, {0, 1, 2, 5}, {0, 2, 1, 4}}).find("not a manifold"),
            std::string::npos);
  // A flat tetrahedron: its fourth node lies in the plane of the other three.
  const std::vector<double> flat = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  try {
    extract_boundary_faces(std::vector<std::array<int, 4>>{{0, 1, 2, 3}}, flat);
    ADD_FAILURE() << "a flat tetrahedron was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("zero volume"), std::string::npos);
  }
}

TEST(SurfaceExtraction, ClassifierChecksItsInput) {
  const std::vector<std::array<int, 3>> faces = {{0, 1, 2}};
  EXPECT_THROW(classify_faces(faces, 2, [](const std::array<int, 3>&) { return 2; }), InputError);
  const std::vector<std::vector<int>> bad = {{0, 1, 7}};
  EXPECT_THROW(classify_faces_by_node_sets(faces, 3, bad), InputError);
  // Overlapping sets: the first wins and the overlap is counted.
  const std::vector<std::vector<int>> overlap = {{0, 1, 2}, {2, 1, 0}};
  const FaceGroups g = classify_faces_by_node_sets(faces, 3, overlap);
  EXPECT_EQ(g.group[0], 0);
  EXPECT_EQ(g.ambiguous, 1);
}

// The extracted lumen faces feed the IB subdivision of triangles directly.
TEST(SurfaceExtraction, LumenFacesGiveIbPointsWithTheirArea) {
  const Tube tube(24, 2, 6);
  const BoundaryFaces b = extract_boundary_faces(tube.tets, tube.x);
  const std::vector<std::vector<int>> sets = {tube.inner};
  const FaceGroups g = classify_faces_by_node_sets(b.faces, tube.x.size() / 3, sets);
  std::vector<std::array<int, 3>> lumen;
  double area = 0;
  for (const int f : g.faces[0]) {
    lumen.push_back(b.faces[f]);
    const Vec3 a = at(tube.x, b.faces[f][0]);
    area += 0.5 * (at(tube.x, b.faces[f][1]) - a).cross(at(tube.x, b.faces[f][2]) - a).norm();
  }
  const IbPointSet p = subdivide_triangles(tube.x, lumen, 0.036);
  EXPECT_NEAR(p.stats.total_area / area, 1.0, 1e-12);
  EXPECT_EQ(p.stats.above_h, 0);
  EXPECT_LE(p.stats.max_edge, 0.036 * (1 + 1e-12));
}

}  // namespace
}  // namespace urosim::geometry
