/// Element checks, quality figures and boundary extraction of mesh.hpp.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <unordered_map>

#include "common/error.hpp"
#include "solid/mesh.hpp"

namespace urosim::solid {
namespace {

using P3 = std::array<double, 3>;

P3 sub(const P3& a, const P3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
double dot(const P3& a, const P3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
P3 cross(const P3& a, const P3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const P3& a) {
  return std::sqrt(dot(a, a));
}

P3 point(const TetMesh& m, int n) {
  return {m.x[3 * n], m.x[3 * n + 1], m.x[3 * n + 2]};
}

/// The four faces of a positively oriented tetrahedron (a, b, c, d), each ordered so that its
/// right-hand normal points away from the opposite node.
constexpr int kOutwardFace[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

/// Sorted node triple: the same key for a face whichever tetrahedron sees it.
struct FaceKey {
  std::array<int, 3> n;
  explicit FaceKey(std::array<int, 3> f) : n(f) { std::sort(n.begin(), n.end()); }
  bool operator==(const FaceKey&) const = default;
};

struct FaceKeyHash {
  size_t operator()(const FaceKey& k) const {
    // splitmix64 finaliser over the packed triple: node indices of neighbouring faces differ in
    // their low bits, which std::hash<int> would leave clustered.
    uint64_t h = static_cast<uint64_t>(static_cast<uint32_t>(k.n[0]));
    h = h * 0x9E3779B97F4A7C15ULL ^ static_cast<uint32_t>(k.n[1]);
    h = h * 0x9E3779B97F4A7C15ULL ^ static_cast<uint32_t>(k.n[2]);
    h ^= h >> 30;
    h *= 0xBF58476D1CE4E5B9ULL;
    h ^= h >> 27;
    h *= 0x94D049BB133111EBULL;
    h ^= h >> 31;
    return static_cast<size_t>(h);
  }
};

double signed_volume(const TetMesh& m, const std::array<int, 4>& t) {
  const P3 p0 = point(m, t[0]);
  return dot(sub(point(m, t[1]), p0), cross(sub(point(m, t[2]), p0), sub(point(m, t[3]), p0))) /
         6.0;
}

std::string describe(const TetMesh& m, int e) {
  const auto& t = m.tets[e];
  return cat("tetrahedron ", e + 1, " (nodes ", t[0] + 1, " ", t[1] + 1, " ", t[2] + 1, " ",
             t[3] + 1, ")");
}

}  // namespace

MeshQuality check_mesh(const TetMesh& mesh, const std::string& source) {
  UROSIM_CHECK(mesh.x.size() % 3 == 0, source, ": ", mesh.x.size(),
               " coordinates is not 3 per node");
  UROSIM_CHECK(mesh.num_tets() > 0, source, ": the mesh has no tetrahedra; accepted: a 3D mesh");
  const int nn = mesh.num_nodes();
  MeshQuality q;
  q.min_altitude = std::numeric_limits<double>::infinity();
  q.min_dihedral_deg = 180.0;
  for (int e = 0; e < mesh.num_tets(); ++e) {
    const auto& t = mesh.tets[e];
    for (int a = 0; a < 4; ++a)
      UROSIM_CHECK(t[a] >= 0 && t[a] < nn, source, ": tetrahedron ", e + 1, " references node ",
                   t[a] + 1, " of ", nn, "; accepted: node indices 1 to ", nn);
    std::array<P3, 4> p;
    for (int a = 0; a < 4; ++a)
      p[a] = point(mesh, t[a]);
    double edge_sum = 0, longest = 0;
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) {
        const double len = norm(sub(p[b], p[a]));
        edge_sum += len;
        longest = std::max(longest, len);
      }
    const double mean_edge = edge_sum / 6.0;
    const double v = signed_volume(mesh, t);
    // Degenerate before inverted: a flat element has a volume of either sign from round-off.
    UROSIM_CHECK(std::abs(v) >= 1e-12 * mean_edge * mean_edge * mean_edge, source, ": ",
                 describe(mesh, e), " is degenerate (volume ", v, " cm3, mean edge ", mean_edge,
                 " cm); accepted: volumes above 1e-12 of the mean edge cubed, remove coincident "
                 "or coplanar nodes");
    UROSIM_CHECK(v > 0, source, ": ", describe(mesh, e), " is inverted (volume ", v,
                 " cm3); accepted: positive volumes, check the node ordering of the mesh");
    q.total_volume += v;

    double tet_min_altitude = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 4; ++a) {
      // The face kOutwardFace[3 - a] is the one opposite vertex a.
      const auto& f = kOutwardFace[3 - a];
      const double area = 0.5 * norm(cross(sub(p[f[1]], p[f[0]]), sub(p[f[2]], p[f[0]])));
      tet_min_altitude = std::min(tet_min_altitude, 3.0 * v / area);
    }
    q.min_altitude = std::min(q.min_altitude, tet_min_altitude);
    q.max_aspect_ratio = std::max(q.max_aspect_ratio, longest / tet_min_altitude);

    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) {
        int others[2], k = 0;
        for (int c = 0; c < 4; ++c)
          if (c != a && c != b) others[k++] = c;
        // The angle between the two faces at edge ab is the angle between their normals taken
        // as edge x (other vertex); atan2 keeps it accurate near 0 and 180 degrees.
        const P3 edge = sub(p[b], p[a]);
        const P3 n1 = cross(edge, sub(p[others[0]], p[a]));
        const P3 n2 = cross(edge, sub(p[others[1]], p[a]));
        const double angle = std::atan2(norm(cross(n1, n2)), dot(n1, n2));
        q.min_dihedral_deg = std::min(q.min_dihedral_deg, angle * 180.0 / std::numbers::pi);
      }
  }
  return q;
}

std::vector<std::array<int, 3>> boundary_faces(const TetMesh& mesh) {
  std::unordered_map<FaceKey, int, FaceKeyHash> seen;
  seen.reserve(3 * mesh.tets.size() + 16);
  auto face = [&](int e, int k) {
    const auto& t = mesh.tets[e];
    return std::array<int, 3>{t[kOutwardFace[k][0]], t[kOutwardFace[k][1]], t[kOutwardFace[k][2]]};
  };
  for (int e = 0; e < mesh.num_tets(); ++e)
    for (int k = 0; k < 4; ++k)
      ++seen[FaceKey(face(e, k))];

  // A second pass over the elements, rather than over the table, keeps the output order
  // independent of the hash layout.
  std::vector<std::array<int, 3>> out;
  for (int e = 0; e < mesh.num_tets(); ++e) {
    // An inverted element's node order points its faces inward; outward is geometric.
    const bool flip = signed_volume(mesh, mesh.tets[e]) < 0;
    for (int k = 0; k < 4; ++k) {
      auto f = face(e, k);
      if (seen.find(FaceKey(f))->second != 1) continue;
      if (flip) std::swap(f[1], f[2]);
      out.push_back(f);
    }
  }
  return out;
}

}  // namespace urosim::solid
