#pragma once
/// Point kernels of the lumen contact (STYLE rule 5): the node-to-triangle projection and the
/// penalty pair force with its reaction, pure functions of one node and one face. The loops over
/// nodes and candidate faces live in contact.cpp; the search in contact_search.cpp.
#include <algorithm>
#include <array>

#include "solid/tet_kernels.hpp"

namespace urosim::solid {

/// A node against the plane of one triangle.
struct PointTriangle {
  double d = 0;               ///< signed distance along the face's unit normal (cm; > 0 in front)
  std::array<double, 3> w{};  ///< barycentric coordinates of the projection (sum to 1)
  bool inside = false;        ///< every w >= -tolerance
};

/// Projects x onto the plane of triangle (a, b, c) along its unit normal n (n = (b-a)x(c-a) /
/// |...|) and reports the signed distance and the barycentric coordinates of the foot point.
/// `two_area` = |(b-a)x(c-a)| > 0. The in-plane part of x - a fixes the barycentrics; the normal
/// part does not enter ((n x e) . n = 0), so no explicit foot point is formed.
inline PointTriangle project_point(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c,
                                   const Vec3& n, double two_area, double tolerance) {
  PointTriangle r;
  const Vec3 p = x - a;
  r.d = n.dot(p);
  const double inv = 1.0 / two_area;
  r.w[1] = n.dot(p.cross(c - a)) * inv;
  r.w[2] = n.dot((b - a).cross(p)) * inv;
  r.w[0] = 1.0 - r.w[1] - r.w[2];
  r.inside = r.w[0] >= -tolerance && r.w[1] >= -tolerance && r.w[2] >= -tolerance;
  return r;
}

/// The same projection as three affine functions of x, prepared once per face and step (12
/// doubles: n, n.a, u1, u1.a, u2, u2.a with u1 = (c-a) x n / |..|, u2 = n x (b-a) / |..|, so that
/// d = n.x - n.a, w1 = u1.x - u1.a, w2 = u2.x - u2.a by the cyclic triple product). A node tests a
/// face with one contiguous read and nine multiply-adds, and stops at the first failed test.
inline void face_frame(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n, double two_area,
                       double* frame) {
  const Vec3 u1 = (c - a).cross(n) / two_area, u2 = n.cross(b - a) / two_area;
  for (int k = 0; k < 3; ++k) {
    frame[k] = n[k];
    frame[4 + k] = u1[k];
    frame[8 + k] = u2[k];
  }
  frame[3] = n.dot(a);
  frame[7] = u1.dot(a);
  frame[11] = u2.dot(a);
}

inline double frame_dot(const double* row, const Vec3& x) {
  return row[0] * x[0] + row[1] * x[1] + row[2] * x[2] - row[3];
}

/// Weights for spreading a reaction: the barycentrics clamped to [0, 1] and renormalised, so a
/// foot point just outside an edge (within the tolerance) never pulls a vertex the wrong way and
/// the weights still sum to 1 (linear momentum is conserved to round-off).
inline std::array<double, 3> reaction_weights(const std::array<double, 3>& w) {
  std::array<double, 3> c{std::clamp(w[0], 0.0, 1.0), std::clamp(w[1], 0.0, 1.0),
                          std::clamp(w[2], 0.0, 1.0)};
  const double s = c[0] + c[1] + c[2];
  for (double& v : c)
    v /= s;
  return c;
}

/// The pair of a normal force F (dyn): F n on the node, -F n on the face's nodes split by
/// `weights`. Writes 4 force vectors: the node's and the three vertices'. Their sum is
/// F n (1 - sum weights) = 0 to round-off.
inline void pair_forces(double force, const Vec3& n, const std::array<double, 3>& weights,
                        std::array<Vec3, 4>& out) {
  const Vec3 f = force * n;
  out[0] = f;
  for (int j = 0; j < 3; ++j)
    out[1 + j] = -weights[j] * f;
}

/// The penalty pair: a node penetrating a face by `depth` > 0 (cm) with tributary area `area`
/// (cm^2) under penalty `k` (Ba/cm, per pass) gets F = k depth area (dyn) along +n (out of the
/// face's solid).
inline void pair_forces(double k, double depth, double area, const Vec3& n,
                        const std::array<double, 3>& weights, std::array<Vec3, 4>& out) {
  pair_forces(k * depth * area, n, weights, out);
}

}  // namespace urosim::solid
