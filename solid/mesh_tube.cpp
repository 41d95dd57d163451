/// The structured tube generator of mesh.hpp.
#include <climits>
#include <cmath>
#include <numbers>
#include <utility>

#include "common/error.hpp"
#include "solid/mesh.hpp"

namespace urosim::solid {
namespace {

/// Node numbering of the (theta, r, z) grid; theta fastest so that the wrap is a modulo.
struct TubeGrid {
  int around, through, along;

  int node(int it, int ir, int iz) const {
    return (iz * (through + 1) + ir) * around + it % around;
  }
  int radial_of(int n) const { return (n / around) % (through + 1); }
  int axial_of(int n) const { return n / (around * (through + 1)); }
};

double signed_volume(const std::vector<double>& x, const std::array<int, 4>& t) {
  const double* p0 = &x[3 * t[0]];
  double e[3][3];
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c)
      e[a][c] = x[3 * t[a + 1] + c] - p0[c];
  return (e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
          e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
          e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0])) /
         6.0;
}

void check_spec(const TubeSpec& s) {
  UROSIM_CHECK(s.inner_radius > 0 && s.outer_radius > s.inner_radius, "tube: inner_radius ",
               s.inner_radius, " cm and outer_radius ", s.outer_radius,
               " cm; accepted: 0 < inner_radius < outer_radius");
  UROSIM_CHECK(s.length > 0, "tube: length ", s.length, " cm; accepted: a positive length");
  // Fewer than 3 elements around folds the polygon onto itself (zero or negative volumes).
  UROSIM_CHECK(s.around >= 3, "tube: around = ", s.around, "; accepted: 3 or more elements");
  UROSIM_CHECK(s.through >= 1 && s.along >= 1, "tube: through = ", s.through, ", along = ", s.along,
               "; accepted: 1 or more elements each");
  const long long nodes = 1LL * s.around * (s.through + 1) * (s.along + 1);
  const long long tets = 6LL * s.around * s.through * s.along;
  UROSIM_CHECK(nodes < INT_MAX && tets < INT_MAX, "tube: ", tets,
               " tetrahedra exceed the 32-bit index range; accepted: fewer elements");
}

}  // namespace

TetMesh generate_tube(const TubeSpec& spec) {
  check_spec(spec);
  const TubeGrid g{spec.around, spec.through, spec.along};
  TetMesh mesh;
  const int num_nodes = g.around * (g.through + 1) * (g.along + 1);
  mesh.x.resize(3 * static_cast<size_t>(num_nodes));
  for (int iz = 0; iz <= g.along; ++iz)
    for (int ir = 0; ir <= g.through; ++ir)
      for (int it = 0; it < g.around; ++it) {
        const double theta = 2.0 * std::numbers::pi * it / g.around;
        const double r = spec.inner_radius + (spec.outer_radius - spec.inner_radius) * ir /
                                                 static_cast<double>(g.through);
        double* p = &mesh.x[3 * static_cast<size_t>(g.node(it, ir, iz))];
        p[0] = r * std::cos(theta);
        p[1] = r * std::sin(theta);
        p[2] = spec.length * iz / static_cast<double>(g.along);
      }

  // Kuhn split: each tetrahedron walks from corner 000 to 111 adding one unit step per axis, in
  // the order of a permutation. Every cell cuts its faces along the same index-space diagonal, so
  // neighbours (also across the theta wrap, which is only a renumbering) share whole triangles.
  static constexpr int kAxisOrder[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                           {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  mesh.tets.reserve(6 * static_cast<size_t>(g.around) * g.through * g.along);
  for (int iz = 0; iz < g.along; ++iz)
    for (int ir = 0; ir < g.through; ++ir)
      for (int it = 0; it < g.around; ++it) {
        std::array<int, 8> corner;  // bit 0: theta, bit 1: r, bit 2: z
        for (int c = 0; c < 8; ++c)
          corner[c] = g.node(it + (c & 1), ir + ((c >> 1) & 1), iz + ((c >> 2) & 1));
        for (const auto& order : kAxisOrder) {
          std::array<int, 4> t;
          int corner_bits = 0;
          t[0] = corner[0];
          for (int k = 0; k < 3; ++k) {
            corner_bits |= 1 << order[k];
            t[k + 1] = corner[corner_bits];
          }
          // (theta, r, z) is a left-handed ordering of cylindrical coordinates, so the sign
          // follows the parity of the permutation times -1; the volume decides it directly.
          if (signed_volume(mesh.x, t) < 0) std::swap(t[1], t[2]);
          mesh.tets.push_back(t);
        }
      }

  auto& ns = mesh.node_sets;
  for (int n = 0; n < num_nodes; ++n) {
    if (g.radial_of(n) == 0) ns["inner"].push_back(n);
    if (g.radial_of(n) == g.through) ns["outer"].push_back(n);
    if (g.axial_of(n) == 0) ns["end_lo"].push_back(n);
    if (g.axial_of(n) == g.along) ns["end_hi"].push_back(n);
    ns["all"].push_back(n);
  }

  // The boundary comes out of boundary_faces already oriented outward; a face belongs to the set
  // whose grid coordinate all three of its nodes share (no boundary triangle lies on an edge).
  for (const char* name : {"inner", "outer", "end_lo", "end_hi"})
    mesh.face_sets[name];
  for (const auto& f : boundary_faces(mesh)) {
    auto all = [&](auto coord, int value) {
      return coord(f[0]) == value && coord(f[1]) == value && coord(f[2]) == value;
    };
    auto radial = [&](int n) { return g.radial_of(n); };
    auto axial = [&](int n) { return g.axial_of(n); };
    if (all(radial, 0))
      mesh.face_sets["inner"].push_back(f);
    else if (all(radial, g.through))
      mesh.face_sets["outer"].push_back(f);
    else if (all(axial, 0))
      mesh.face_sets["end_lo"].push_back(f);
    else if (all(axial, g.along))
      mesh.face_sets["end_hi"].push_back(f);
    else
      UROSIM_ASSERT(false && "tube boundary face on no set");
  }

  // One section ring per z layer (the contraction and intra-abdominal pressure act on them). The
  // numbering makes a layer's nodes contiguous, so they come out sorted; theta increases
  // counter-clockwise about +z, the tangent.
  mesh.rings.resize(g.along + 1);
  for (int iz = 0; iz <= g.along; ++iz) {
    MeshRing& ring = mesh.rings[iz];
    ring.arc_length = spec.length * iz / static_cast<double>(g.along);
    ring.centre = {0.0, 0.0, ring.arc_length};
    ring.tangent = {0.0, 0.0, 1.0};
    for (int ir = 0; ir <= g.through; ++ir)
      for (int it = 0; it < g.around; ++it)
        ring.nodes.push_back(g.node(it, ir, iz));
    for (int it = 0; it < g.around; ++it) {
      ring.outer.push_back(g.node(it, g.through, iz));
      ring.lumen.push_back(g.node(it, 0, iz));
    }
  }
  return mesh;
}

}  // namespace urosim::solid
