/// The swept ureter wall of mesh_ureter.hpp.
#include "solid/mesh_ureter.hpp"

#include <climits>
#include <cmath>
#include <utility>

#include "common/error.hpp"
#include "common/geometry/swept_surface.hpp"

namespace urosim::solid {
namespace {

// Table 4.1. The thesis's sections came from ICEM's curve mesh of the digitised contours; these
// structured sections match its node counts per section (mesh3 to mesh5 one node short: a
// structured section has around x layers nodes, and 139, 61 and 41 are prime).
constexpr UreterResolution kResolutions[] = {
    {"mesh1", 70, 6, 420, 18550, 88608}, {"mesh2", 62, 4, 248, 7688, 33930},
    {"mesh3", 46, 3, 139, 4309, 18000},  {"mesh4", 30, 2, 61, 1891, 6700},
    {"mesh5", 20, 2, 41, 1271, 5039},
};

/// Node numbering: column j fastest, so that the periodic wrap is a modulo and each ring's nodes
/// are one contiguous, sorted block.
struct UreterGrid {
  int rings, layers, around;
  int node(int k, int l, int j) const { return (k * layers + l) * around + j % around; }
  int ring_of(int n) const { return n / (layers * around); }
  int layer_of(int n) const { return (n / around) % layers; }
};

double signed_volume(const std::vector<double>& x, const std::array<int, 4>& t) {
  const double* p0 = &x[3 * static_cast<size_t>(t[0])];
  double e[3][3];
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c)
      e[a][c] = x[3 * static_cast<size_t>(t[a + 1]) + c] - p0[c];
  return (e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
          e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
          e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0])) /
         6.0;
}

void check_spec(const UreterMeshSpec& s, const std::array<double, 2>& seg) {
  const double length = s.centerline.length();
  UROSIM_CHECK(s.element_size > 0 && std::isfinite(s.element_size),
               "ureter mesh: element_size = ", s.element_size, " cm; accepted: > 0 cm");
  UROSIM_CHECK(s.around >= 3, "ureter mesh: around = ", s.around,
               "; accepted: 3 or more points around each contour");
  UROSIM_CHECK(s.layers >= 2, "ureter mesh: layers = ", s.layers,
               "; accepted: 2 or more node layers through the wall (2: lumen and outer)");
  const double slack = 1e-9 * length;
  UROSIM_CHECK(std::isfinite(seg[0]) && std::isfinite(seg[1]) && seg[0] >= -slack &&
                   seg[1] <= length + slack && seg[0] < seg[1],
               "ureter mesh: segment [", seg[0], ", ", seg[1], "] cm is not an interval of ",
               s.centerline.source(), "; accepted: 0 <= s0 < s1 <= ", length,
               " cm (the line's length)");
}

}  // namespace

std::span<const UreterResolution> ureter_resolutions() {
  return kResolutions;
}

const UreterResolution& ureter_resolution(const std::string& name) {
  for (const auto& r : kResolutions)
    if (name == r.name) return r;
  throw InputError(cat("ureter mesh: resolution '", name,
                       "' is not a Table 4.1 mesh; accepted: mesh1, mesh2, mesh3, mesh4, mesh5"));
}

std::array<double, 2> ureter_segment(const UreterMeshSpec& spec) {
  return spec.segment.value_or(std::array<double, 2>{0.0, spec.centerline.length()});
}

TetMesh generate_ureter(const UreterMeshSpec& spec) {
  const std::array<double, 2> seg = ureter_segment(spec);
  check_spec(spec, seg);
  std::vector<double> arcs =
      geometry::SweptSurface::uniform_rings(seg[1] - seg[0], spec.element_size);
  for (double& s : arcs)
    s = std::min(seg[0] + s, spec.centerline.length());
  const long long nodes = 1LL * static_cast<long long>(arcs.size()) * spec.layers * spec.around;
  const long long tets =
      6LL * static_cast<long long>(arcs.size() - 1) * (spec.layers - 1) * spec.around;
  UROSIM_CHECK(3 * nodes < INT_MAX && 4 * tets < INT_MAX, "ureter mesh: ", tets,
               " tetrahedra exceed the 32-bit index range; accepted: a larger element_size or "
               "fewer points per section");
  // Refuses a bend tighter than the section's outer extent, naming its arc length.
  const geometry::SweptSurface wall(spec.section, spec.centerline, arcs, spec.around);
  const UreterGrid g{wall.rings(), spec.layers, wall.points()};

  TetMesh mesh;
  mesh.x.resize(3 * static_cast<size_t>(nodes));
  for (int k = 0; k < g.rings; ++k)
    for (int l = 0; l < g.layers; ++l)
      for (int j = 0; j < g.around; ++j) {
        const Eigen::Vector3d p = wall.layer(k, j, l / static_cast<double>(g.layers - 1));
        for (int c = 0; c < 3; ++c)
          mesh.x[3 * static_cast<size_t>(g.node(k, l, j)) + c] = p[c];
      }

  // Kuhn split as in generate_tube: each tetrahedron walks from corner 000 to 111, one unit step
  // per axis in the order of a permutation, so every cell cuts its faces along the same
  // index-space diagonal and neighbours (across the wrap too) share whole triangles. The axes
  // (around, through, along) are left-handed (outward x counter-clockwise = the tangent), so the
  // even permutations come out negative and are flipped: by parity, not by their computed sign,
  // so that a wall folded by its geometry is found below instead of silently re-oriented.
  static constexpr int kAxisOrder[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                           {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  static constexpr bool kEven[6] = {true, false, false, true, true, false};
  mesh.tets.reserve(static_cast<size_t>(tets));
  for (int k = 0; k + 1 < g.rings; ++k)
    for (int l = 0; l + 1 < g.layers; ++l)
      for (int j = 0; j < g.around; ++j) {
        std::array<int, 8> corner;  // bit 0: around, bit 1: through, bit 2: along
        for (int c = 0; c < 8; ++c)
          corner[c] = g.node(k + ((c >> 2) & 1), l + ((c >> 1) & 1), j + (c & 1));
        for (int p = 0; p < 6; ++p) {
          std::array<int, 4> t;
          int bits = 0;
          t[0] = corner[0];
          for (int a = 0; a < 3; ++a) {
            bits |= 1 << kAxisOrder[p][a];
            t[a + 1] = corner[bits];
          }
          if (kEven[p]) std::swap(t[1], t[2]);
          UROSIM_CHECK(signed_volume(mesh.x, t) > 0, "ureter mesh: the wall folds between rings ",
                       k, " and ", k + 1, " (arc length ", wall.arc_length(k), " to ",
                       wall.arc_length(k + 1), " cm), point ", j, " of ", g.around,
                       ": a tetrahedron is inverted; accepted: a section whose lumen and outer "
                       "points pair up along rays (sampling: equal_angle) and a smaller "
                       "element_size in bends");
          mesh.tets.push_back(t);
        }
      }

  auto& ns = mesh.node_sets;
  for (const char* name : {"lumen", "outer", "end_proximal", "end_distal", "all"})
    ns[name];
  for (int n = 0; n < static_cast<int>(nodes); ++n) {
    if (g.layer_of(n) == 0) ns["lumen"].push_back(n);
    if (g.layer_of(n) == g.layers - 1) ns["outer"].push_back(n);
    if (g.ring_of(n) == 0) ns["end_proximal"].push_back(n);
    if (g.ring_of(n) == g.rings - 1) ns["end_distal"].push_back(n);
    ns["all"].push_back(n);
  }

  // boundary_faces orients outward; a face belongs to the set whose grid coordinate its three
  // nodes share. Lumen and outer faces span two rings and end faces two layers, so no face can
  // match two sets.
  for (const char* name : {"lumen", "outer", "end_proximal", "end_distal"})
    mesh.face_sets[name];
  for (const auto& f : boundary_faces(mesh)) {
    auto all = [&](auto coord, int value) {
      return coord(f[0]) == value && coord(f[1]) == value && coord(f[2]) == value;
    };
    auto layer = [&](int n) { return g.layer_of(n); };
    auto ring = [&](int n) { return g.ring_of(n); };
    if (all(layer, 0))
      mesh.face_sets["lumen"].push_back(f);
    else if (all(layer, g.layers - 1))
      mesh.face_sets["outer"].push_back(f);
    else if (all(ring, 0))
      mesh.face_sets["end_proximal"].push_back(f);
    else if (all(ring, g.rings - 1))
      mesh.face_sets["end_distal"].push_back(f);
    else
      UROSIM_ASSERT(false && "ureter boundary face on no set");
  }

  mesh.rings.resize(g.rings);
  for (int k = 0; k < g.rings; ++k) {
    MeshRing& r = mesh.rings[k];
    const geometry::Frame& f = wall.frame(k);
    r.arc_length = wall.arc_length(k);
    for (int c = 0; c < 3; ++c) {
      r.centre[c] = f.position[c];
      r.tangent[c] = f.tangent[c];
    }
    r.nodes.resize(static_cast<size_t>(g.layers) * g.around);
    for (size_t i = 0; i < r.nodes.size(); ++i)
      r.nodes[i] = g.node(k, 0, 0) + static_cast<int>(i);
    for (int j = 0; j < g.around; ++j) {
      r.lumen.push_back(g.node(k, 0, j));
      r.outer.push_back(g.node(k, g.layers - 1, j));
    }
  }
  return mesh;
}

}  // namespace urosim::solid
