#include "common/geometry/surface_extraction.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "common/error.hpp"

namespace urosim::geometry {
namespace {

using Vec3 = Eigen::Vector3d;

Vec3 position(std::span<const double> x, int node) {
  return {x[3 * node], x[3 * node + 1], x[3 * node + 2]};
}

// A face by its sorted node triple: the key is the same from both tetrahedra sharing it.
struct FaceKey {
  int a, b, c;
  bool operator==(const FaceKey&) const = default;
};

FaceKey key_of(int p, int q, int r) {
  if (p > q) std::swap(p, q);
  if (q > r) std::swap(q, r);
  if (p > q) std::swap(p, q);
  return {p, q, r};
}

// splitmix64 finaliser over the packed triple: node indices of neighbouring faces differ in few
// low bits, and std::hash<int> is the identity, so a plain combination would cluster buckets.
struct FaceHash {
  std::size_t operator()(const FaceKey& k) const {
    std::uint64_t h = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.a)) << 32) ^
                      static_cast<std::uint32_t>(k.b);
    h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.c)) * 0x9e3779b97f4a7c15ULL;
    h ^= h >> 30;
    h *= 0xbf58476d1ce4e5b9ULL;
    h ^= h >> 27;
    h *= 0x94d049bb133111ebULL;
    h ^= h >> 31;
    return static_cast<std::size_t>(h);
  }
};

// Local faces of a tetrahedron (a, b, c, d): each triple with the node it leaves out.
constexpr int kFace[4][4] = {{1, 2, 3, 0}, {0, 2, 3, 1}, {0, 1, 3, 2}, {0, 1, 2, 3}};

FaceGroups group_lists(std::vector<int> group, int group_count) {
  FaceGroups out;
  out.faces.resize(group_count);
  for (std::size_t f = 0; f < group.size(); ++f) {
    if (group[f] < 0)
      out.unassigned.push_back(static_cast<int>(f));
    else
      out.faces[group[f]].push_back(static_cast<int>(f));
  }
  out.group = std::move(group);
  return out;
}

}  // namespace

BoundaryFaces extract_boundary_faces(std::span<const std::array<int, 4>> tets,
                                     std::span<const double> positions) {
  UROSIM_CHECK(positions.size() % 3 == 0, "boundary faces: ", positions.size(),
               " position values is not 3 per node");
  const long nodes = static_cast<long>(positions.size() / 3);
  for (std::size_t t = 0; t < tets.size(); ++t) {
    const auto& e = tets[t];
    for (int i = 0; i < 4; ++i) {
      UROSIM_CHECK(e[i] >= 0 && e[i] < nodes, "boundary faces: tetrahedron ", t, " names node ",
                   e[i], ", outside [0, ", nodes, ")");
      for (int j = 0; j < i; ++j)
        UROSIM_CHECK(e[i] != e[j], "boundary faces: tetrahedron ", t, " repeats node ", e[i]);
    }
  }

  // Pass 1: how many tetrahedra hold each face. Interior faces appear twice, so there are about
  // two distinct faces per tetrahedron.
  std::unordered_map<FaceKey, int, FaceHash> count;
  count.reserve(2 * tets.size() + 16);
  for (std::size_t t = 0; t < tets.size(); ++t) {
    const auto& e = tets[t];
    for (const auto& lf : kFace) {
      const int n = ++count[key_of(e[lf[0]], e[lf[1]], e[lf[2]])];
      UROSIM_CHECK(n <= 2, "boundary faces: the face (", e[lf[0]], ", ", e[lf[1]], ", ", e[lf[2]],
                   ") of tetrahedron ", t,
                   " is shared by more than two tetrahedra: the mesh is not a manifold");
    }
  }

  // Pass 2, in input order: the faces seen once, turned to face away from their fourth node.
  BoundaryFaces out;
  for (std::size_t t = 0; t < tets.size(); ++t) {
    const auto& e = tets[t];
    const Vec3 p[4] = {position(positions, e[0]), position(positions, e[1]),
                       position(positions, e[2]), position(positions, e[3])};
    double longest = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < i; ++j)
        longest = std::max(longest, (p[i] - p[j]).norm());
    const double six_volume = (p[1] - p[0]).cross(p[2] - p[0]).dot(p[3] - p[0]);
    UROSIM_CHECK(std::abs(six_volume) > 1e-12 * longest * longest * longest,
                 "boundary faces: tetrahedron ", t, " has zero volume (longest edge ", longest,
                 " cm): its outward side is undefined");
    for (const auto& lf : kFace) {
      std::array<int, 3> f = {e[lf[0]], e[lf[1]], e[lf[2]]};
      if (count.at(key_of(f[0], f[1], f[2])) != 1) continue;
      const Vec3 n = (p[lf[1]] - p[lf[0]]).cross(p[lf[2]] - p[lf[0]]);
      if (n.dot(p[lf[3]] - p[lf[0]]) > 0) std::swap(f[1], f[2]);
      out.faces.push_back(f);
      out.tet.push_back(static_cast<int>(t));
    }
  }
  return out;
}

FaceGroups classify_faces(std::span<const std::array<int, 3>> faces, int group_count,
                          const std::function<int(const std::array<int, 3>&)>& group_of) {
  UROSIM_CHECK(group_count >= 0, "classify faces: group count ", group_count, " is negative");
  std::vector<int> group(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const int g = group_of(faces[f]);
    UROSIM_CHECK(g >= -1 && g < group_count, "classify faces: face ", f, " was given group ", g,
                 "; accepted: -1 (none) or 0..", group_count - 1);
    group[f] = g;
  }
  return group_lists(std::move(group), group_count);
}

FaceGroups classify_faces_by_node_sets(std::span<const std::array<int, 3>> faces, int node_count,
                                       std::span<const std::vector<int>> node_sets) {
  UROSIM_CHECK(node_sets.size() <= 64, "classify faces: ", node_sets.size(),
               " node sets; at most 64 are supported");
  // One bit per set and node: a face's sets are the AND of its three nodes' masks.
  std::vector<std::uint64_t> mask(std::max(node_count, 0), 0);
  for (std::size_t s = 0; s < node_sets.size(); ++s)
    for (const int n : node_sets[s]) {
      UROSIM_CHECK(n >= 0 && n < node_count, "classify faces: node set ", s, " names node ", n,
                   ", outside [0, ", node_count, ")");
      mask[n] |= std::uint64_t{1} << s;
    }
  std::vector<int> group(faces.size(), -1);
  long ambiguous = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    for (const int n : faces[f])
      UROSIM_CHECK(n >= 0 && n < node_count, "classify faces: face ", f, " names node ", n,
                   ", outside [0, ", node_count, ")");
    const std::uint64_t m = mask[faces[f][0]] & mask[faces[f][1]] & mask[faces[f][2]];
    if (m == 0) continue;
    group[f] = std::countr_zero(m);
    if ((m & (m - 1)) != 0) ++ambiguous;
  }
  FaceGroups out = group_lists(std::move(group), static_cast<int>(node_sets.size()));
  out.ambiguous = ambiguous;
  return out;
}

}  // namespace urosim::geometry
