// Tests of the per-tet kernels against the thesis's own statement of the nodal forces (Eq 2.46:
// the Cauchy traction on each deformed face, one third to each of its nodes), and of the
// properties any correct element must have: equilibrium, the patch test, objectivity.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <vector>

#include "solid/tet_kernels.hpp"

namespace {

using urosim::solid::Mat3;
using urosim::solid::TetResponse;
using urosim::solid::Vec3;

constexpr double kYoung = 50000.0;  // Ba, the thesis's linear wall (L.1859)
constexpr double kNu = 0.35;
constexpr double kShear = kYoung / (2.0 * (1.0 + kNu));
constexpr double kDamping = 2.5;  // P; non-zero so that the viscous stress is in every force

using Nodes = std::array<Vec3, 4>;

std::array<const double*, 4> ptrs(const Nodes& n) {
  return {n[0].data(), n[1].data(), n[2].data(), n[3].data()};
}

Nodes map(const Mat3& A, const Nodes& X) {
  Nodes y;
  for (int a = 0; a < 4; ++a)
    y[a] = A * X[a];
  return y;
}

TetResponse respond(const Nodes& X, const Nodes& x, const Nodes& v, double mu_bar = kDamping) {
  const auto ref = urosim::solid::make_reference(ptrs(X));
  return urosim::solid::tet_response(ptrs(x), ptrs(v), ref, kNu, mu_bar,
                                     [](double) { return kShear; });
}

Nodes at_rest() {
  return {Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
}

Nodes unit_tet() {
  return {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
}

Nodes irregular_tet() {
  return {Vec3(0.11, -0.07, 0.03), Vec3(0.52, 0.04, -0.09), Vec3(0.18, 0.61, 0.12),
          Vec3(0.02, 0.21, 0.47)};
}

Mat3 rotation(double deg, const Vec3& axis) {
  return Eigen::AngleAxisd(deg * std::numbers::pi / 180.0, axis.normalized()).toRotationMatrix();
}

Mat3 general_F() {
  Mat3 F;  // non-symmetric, every entry non-zero, det ~ 1.06; then rotated 40 degrees
  F << 1.04, 0.07, -0.03, -0.05, 0.98, 0.06, 0.02, -0.04, 1.03;
  return rotation(40.0, Vec3(0.3, 1.0, -0.5)) * F;
}

Mat3 general_Fdot() {
  Mat3 L;  // 1/s
  L << 0.8, -1.3, 0.4, 2.1, -0.5, 0.9, -0.7, 0.3, 1.6;
  return L * general_F();
}

double max_norm(const std::array<Vec3, 4>& f) {
  double m = 0;
  for (const Vec3& v : f)
    m = std::max(m, v.norm());
  return m;
}

/// Eq 2.46 the thesis's way: the force a face's traction T n A exerts, one third on each of its
/// nodes. The element's own stress pulls its nodes toward its inside when it is stretched (the
/// reaction to the outward traction the surroundings apply), hence the minus sign.
std::array<Vec3, 4> face_traction_forces(const Nodes& x, const Mat3& T) {
  std::array<Vec3, 4> f;
  for (Vec3& v : f)
    v.setZero();
  for (int k = 0; k < 4; ++k) {  // the face opposite node k
    const int a = (k + 1) % 4, b = (k + 2) % 4, c = (k + 3) % 4;
    Vec3 nA = 0.5 * (x[b] - x[a]).cross(x[c] - x[a]);
    if (nA.dot(x[k] - x[a]) > 0) nA = -nA;  // outward: away from the opposite node
    const Vec3 traction = T * nA;
    for (const int n : {a, b, c})
      f[n] -= traction / 3.0;
  }
  return f;
}

struct Case {
  const char* name;
  Mat3 F, Fdot;
};

std::vector<Case> cases() {
  Mat3 shear = Mat3::Identity();
  shear(0, 2) = 0.4;
  return {{"uniaxial", Vec3(1.1, 1.0, 1.0).asDiagonal(), Mat3::Zero()},
          {"compression", Vec3(0.9, 0.95, 0.97).asDiagonal(), Mat3::Zero()},
          {"large shear", shear, Mat3::Zero()},
          {"general, moving", general_F(), general_Fdot()}};
}

// Guards Eq 2.46: the kernel's -V0 P Dm^-T must equal the traction-by-thirds of the thesis
// (thesis L.929-931) on every node, on a regular and an irregular tet. 1e-12 relative: both are
// the same linear function of T, evaluated along different roundoff paths (~1e-15).
TEST(TetKernelEq246, ForcesEqualFaceTractionThirds) {
  for (const Nodes& X : {unit_tet(), irregular_tet()}) {
    for (const Case& c : cases()) {
      const Nodes x = map(c.F, X);
      const TetResponse r = respond(X, x, map(c.Fdot, X));
      const auto expected = face_traction_forces(x, r.cauchy);
      const double scale = max_norm(expected);
      for (int a = 0; a < 4; ++a)
        EXPECT_LE((r.force[a] - expected[a]).norm() / scale, 1e-12) << c.name << " node " << a;
    }
  }
}

// Guards the sign of the internal force (a sign error would make the explicit solver blow up,
// not just be inaccurate): a stretched element pulls each of its nodes toward its inside, a
// compressed one pushes them out. Strict inequalities; the margins are O(1).
TEST(TetKernelEq246, StretchedElementPullsNodesInward) {
  const Nodes X = unit_tet();
  for (const double s : {1.1, 0.9}) {
    const Mat3 F = Vec3(s, s, s).asDiagonal();
    const Nodes x = map(F, X);
    const TetResponse r = respond(X, x, at_rest(), 0.0);
    const Vec3 centroid = 0.25 * (x[0] + x[1] + x[2] + x[3]);
    for (int a = 0; a < 4; ++a) {
      const double inward = r.force[a].dot(centroid - x[a]);
      EXPECT_EQ(inward > 0.0, s > 1.0) << "node " << a << ", inward component " << inward;
    }
  }
  const TetResponse uni = respond(X, map(Vec3(1.1, 1.0, 1.0).asDiagonal(), X), at_rest(), 0.0);
  EXPECT_LT(uni.force[1].x(), 0.0);  // node 1 sits at the stretched end x = 1.1
}

// Guards linear and angular momentum: internal forces sum to zero and have no moment about the
// centroid (the latter needs a symmetric stress, so it also catches a non-symmetrised L in D).
// 1e-12 relative to the sum of magnitudes (resp. of |r| |f|), whose cancellation this measures.
TEST(TetKernelEq246, ForcesAreInEquilibrium) {
  for (const Nodes& X : {unit_tet(), irregular_tet()}) {
    const Nodes x = map(general_F(), X);
    const TetResponse r = respond(X, x, map(general_Fdot(), X));
    const Vec3 centroid = 0.25 * (x[0] + x[1] + x[2] + x[3]);
    Vec3 sum = Vec3::Zero(), moment = Vec3::Zero();
    double fsum = 0, msum = 0;
    for (int a = 0; a < 4; ++a) {
      sum += r.force[a];
      moment += (x[a] - centroid).cross(r.force[a]);
      fsum += r.force[a].norm();
      msum += (x[a] - centroid).norm() * r.force[a].norm();
    }
    EXPECT_LE(sum.norm() / fsum, 1e-12);
    EXPECT_LE(moment.norm() / msum, 1e-12);
  }
}

// ---- Patch test on a cube ---------------------------------------------------------------------

struct Mesh {
  std::vector<Vec3> X;
  std::vector<std::array<int, 4>> tets;
};

Nodes nodes_of(const std::vector<Vec3>& p, const std::array<int, 4>& t) {
  return {p[t[0]], p[t[1]], p[t[2]], p[t[3]]};
}

/// Positive orientation, as TetMesh guarantees (the kernel relies on it: V0 is signed).
void add_tet(Mesh& m, std::array<int, 4> t) {
  const Nodes n = nodes_of(m.X, t);
  if ((n[1] - n[0]).cross(n[2] - n[0]).dot(n[3] - n[0]) < 0) std::swap(t[2], t[3]);
  m.tets.push_back(t);
}

/// Corner i of the cube of side h has coordinates (bit 0, bit 1, bit 2) * h.
std::vector<Vec3> cube_corners(double h) {
  std::vector<Vec3> p;
  for (int i = 0; i < 8; ++i)
    p.push_back(h * Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  return p;
}

/// The 5-tet cube: a central tet on alternate corners and the four corner tets. No interior node.
Mesh five_tet_cube(double h) {
  Mesh m{cube_corners(h), {}};
  for (const auto& t : std::vector<std::array<int, 4>>{
           {1, 2, 4, 7}, {0, 1, 2, 4}, {3, 1, 2, 7}, {5, 1, 4, 7}, {6, 2, 4, 7}})
    add_tet(m, t);
  return m;
}

/// Each face split into two triangles joined to an interior node, placed off-centre so that the
/// tets are all different.
Mesh twelve_tet_cube(double h) {
  Mesh m{cube_corners(h), {}};
  m.X.push_back(h * Vec3(0.43, 0.58, 0.47));
  const int faces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4},
                           {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
  for (const auto& q : faces) {
    add_tet(m, {q[0], q[1], q[2], 8});
    add_tet(m, {q[0], q[2], q[3], 8});
  }
  return m;
}

struct Assembled {
  std::vector<Vec3> x, f;
  std::vector<Mat3> stress;
};

Assembled assemble(const Mesh& m, const Mat3& F, const Mat3& Fdot) {
  Assembled out;
  std::vector<Vec3> v;
  for (const Vec3& X : m.X) {
    out.x.push_back(F * X);
    v.push_back(Fdot * X);
  }
  out.f.assign(m.X.size(), Vec3::Zero());
  for (const auto& t : m.tets) {
    const TetResponse r = respond(nodes_of(m.X, t), nodes_of(out.x, t), nodes_of(v, t));
    for (int a = 0; a < 4; ++a)
      out.f[t[a]] += r.force[a];
    out.stress.push_back(r.cauchy);
  }
  return out;
}

/// Boundary triangles (seen by one tet only), oriented outward, in the deformed positions `x`.
std::vector<std::array<int, 3>> boundary(const Mesh& m, const std::vector<Vec3>& x) {
  std::map<std::array<int, 3>, std::pair<int, std::array<int, 4>>> seen;
  for (const auto& t : m.tets)
    for (int k = 0; k < 4; ++k) {
      std::array<int, 4> f = {t[(k + 1) % 4], t[(k + 2) % 4], t[(k + 3) % 4], t[k]};
      std::array<int, 3> key = {f[0], f[1], f[2]};
      std::sort(key.begin(), key.end());
      auto& [count, face] = seen[key];
      ++count;
      face = f;
    }
  std::vector<std::array<int, 3>> out;
  for (const auto& [key, entry] : seen) {
    if (entry.first != 1) continue;
    auto f = entry.second;
    if ((x[f[1]] - x[f[0]]).cross(x[f[2]] - x[f[0]]).dot(x[f[3]] - x[f[0]]) > 0)
      std::swap(f[1], f[2]);
    out.push_back({f[0], f[1], f[2]});
  }
  return out;
}

// The patch test: under a homogeneous F (with a homogeneous rate, so the damping is in it too)
// every element has the same stress, interior forces cancel, and each boundary node carries
// exactly its thirds of -T n A of the outer triangles it touches, so each face of the cube
// carries -T n A in total. 1e-12 relative to the largest nodal force: assembly only adds
// roundoff.
TEST(TetKernelPatch, HomogeneousDeformationOfCube) {
  const double h = 0.2;  // cm, a ureter-sized element
  for (const Mesh& m : {five_tet_cube(h), twelve_tet_cube(h)}) {
    const Assembled a = assemble(m, general_F(), general_Fdot());
    const Mat3& T = a.stress.front();
    for (const Mat3& s : a.stress)
      EXPECT_LE((s - T).norm() / T.norm(), 1e-12);

    std::vector<Vec3> expected(m.X.size(), Vec3::Zero());
    for (const auto& tri : boundary(m, a.x)) {
      const Vec3 nA = 0.5 * (a.x[tri[1]] - a.x[tri[0]]).cross(a.x[tri[2]] - a.x[tri[0]]);
      for (const int n : tri)
        expected[n] -= T * nA / 3.0;
    }
    EXPECT_EQ(boundary(m, a.x).size(), 12u);  // two triangles per cube face
    double scale = 0;
    for (const Vec3& f : a.f)
      scale = std::max(scale, f.norm());
    for (std::size_t n = 0; n < m.X.size(); ++n) {
      EXPECT_LE((a.f[n] - expected[n]).norm() / scale, 1e-12)
          << m.tets.size() << " tets, node " << n;
    }
    if (m.X.size() == 9) {
      EXPECT_LE(a.f[8].norm() / scale, 1e-12) << "interior node";
    }
  }
}

// The physical reading of the patch test: hold a cube in uniaxial stress (lateral stretch solved
// so that T22 = T33 = 0); the nodes of the end face x = h then carry -T11 A e1 with A the
// deformed face area, those of x = 0 the opposite. 1e-12 relative: the lateral stress left by
// the bisection is ~1e-11 Ba against T11 ~ 5000 Ba.
TEST(TetKernelPatch, UniaxialStressCubeFaceForces) {
  const double h = 0.2, stretch = 1.1;
  double lo = 0.8, hi = 1.0;  // lateral stretch; T22 increases with it
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    const Mat3 T = urosim::solid::cauchy_stress(Vec3(stretch, mid, mid).asDiagonal(), Mat3::Zero(),
                                                kShear, kNu, 0.0);
    (T(1, 1) > 0 ? hi : lo) = mid;
  }
  const double lateral = 0.5 * (lo + hi);
  for (const Mesh& m : {five_tet_cube(h), twelve_tet_cube(h)}) {
    const Assembled a = assemble(m, Vec3(stretch, lateral, lateral).asDiagonal(), Mat3::Zero());
    const Mat3& T = a.stress.front();
    EXPECT_LE(std::abs(T(1, 1)) / T(0, 0), 1e-13);
    Vec3 end = Vec3::Zero(), start = Vec3::Zero();
    for (std::size_t n = 0; n < 8; ++n)
      (m.X[n].x() > 0 ? end : start) += a.f[n];
    const Vec3 expected = -T(0, 0) * (lateral * h) * (lateral * h) * Vec3::UnitX();
    EXPECT_LE((end - expected).norm() / expected.norm(), 1e-12);
    EXPECT_LE((start + expected).norm() / expected.norm(), 1e-12);
  }
}

// Guards objectivity: a superposed rigid motion x' = R x + c, v' = R v + W x' + w (W skew, a
// spin) must rotate the forces and the stress and leave eps_eq and J unchanged; the spin must not
// enter D. 1e-12 relative: the two evaluations differ only by the roundoff of R.
TEST(TetKernelObjectivity, SuperposedRigidMotion) {
  const Mat3 R = rotation(73.0, Vec3(-0.4, 0.9, 0.2));
  const Vec3 c(0.7, -1.2, 3.1), w(0.2, 0.5, -0.1);
  Mat3 W;  // 1/s
  W << 0, -2.0, 1.5, 2.0, 0, -0.7, -1.5, 0.7, 0;
  for (const Nodes& X : {unit_tet(), irregular_tet()}) {
    for (const Case& cs : cases()) {
      const Nodes x = map(cs.F, X), v = map(cs.Fdot, X);
      Nodes x2, v2;
      for (int a = 0; a < 4; ++a) {
        x2[a] = R * x[a] + c;
        v2[a] = R * v[a] + W * x2[a] + w;
      }
      const TetResponse r1 = respond(X, x, v), r2 = respond(X, x2, v2);
      const double fscale = max_norm(r1.force);
      for (int a = 0; a < 4; ++a)
        EXPECT_LE((r2.force[a] - R * r1.force[a]).norm() / fscale, 1e-12) << cs.name;
      EXPECT_LE((r2.cauchy - R * r1.cauchy * R.transpose()).norm() / r1.cauchy.norm(), 1e-12)
          << cs.name;
      EXPECT_NEAR(r2.eps_eq, r1.eps_eq, 1e-12 * r1.eps_eq) << cs.name;
      EXPECT_NEAR(r2.J, r1.J, 1e-13) << cs.name;
    }
  }
}

// Guards the equivalent stress the summary reports: a uniaxial stress s gives |s| in any frame;
// pure shear tau gives sqrt(3) |tau|; a hydrostatic stress gives 0. Exact up to roundoff.
TEST(TetKernelVonMises, UniaxialShearHydrostatic) {
  const Mat3 R = rotation(37.0, Vec3(1.0, 1.0, -2.0));
  for (const double s : {7485.22, -1234.5}) {
    const Mat3 uni = Vec3(s, 0, 0).asDiagonal();
    EXPECT_NEAR(urosim::solid::von_mises(uni), std::abs(s), 1e-12 * std::abs(s));
    EXPECT_NEAR(urosim::solid::von_mises(R * uni * R.transpose()), std::abs(s),
                1e-12 * std::abs(s));
  }
  Mat3 shear = Mat3::Zero();
  shear(1, 2) = shear(2, 1) = -300.0;
  EXPECT_NEAR(urosim::solid::von_mises(shear), std::sqrt(3.0) * 300.0, 1e-10);
  EXPECT_NEAR(urosim::solid::von_mises(Mat3::Identity() * 4000.0), 0.0, 1e-9);
}

}  // namespace

// The element loop's fast path (cofactor form of the first Piola stress) must give the forces of
// the reference path tet_response, damped and undamped, with K from the shear strain (as printed)
// and from the volume change, to rounding (1e-12 of the force scale).
TEST(TetKernelFastPath, CofactorFormEqualsReferencePath) {
  using namespace urosim::solid;
  const double X[4][3] = {{0, 0, 0}, {0.1, 0.01, 0}, {0.02, 0.12, 0.01}, {0.01, 0.02, 0.09}};
  Mat3 F;
  F << 1.08, 0.05, -0.02, 0.03, 0.93, 0.04, -0.01, 0.06, 1.12;
  Mat3 L;
  L << 0.3, -0.2, 0.1, 0.05, -0.4, 0.2, 0.1, 0.0, 0.25;
  double x[4][3], v[4][3];
  for (int a = 0; a < 4; ++a) {
    const Vec3 p = F * Vec3(X[a][0], X[a][1], X[a][2]), w = L * p;
    for (int c = 0; c < 3; ++c) {
      x[a][c] = p[c];
      v[a][c] = w[c];
    }
  }
  const std::array<const double*, 4> Xp{X[0], X[1], X[2], X[3]}, xp{x[0], x[1], x[2], x[3]},
      vp{v[0], v[1], v[2], v[3]};
  const TetReference ref = make_reference(Xp);
  const auto modulus = [](double eps) { return 18000.0 * (1.0 + 3.0 * eps); };
  for (int k = 0; k < 4; ++k) {
    const double mu = k % 2 ? 2.5 : 0.0;
    const bool volumetric = k >= 2;
    const TetResponse slow = tet_response(xp, vp, ref, 0.35, mu, modulus, volumetric);
    double f[12], eps = 0;
    const double J = k == 0   ? tet_forces<false, true>(xp, vp, ref, 0.35, mu, modulus, f, eps)
                     : k == 1 ? tet_forces<true, true>(xp, vp, ref, 0.35, mu, modulus, f, eps)
                     : k == 2
                         ? tet_forces<false, true, true>(xp, vp, ref, 0.35, mu, modulus, f, eps)
                         : tet_forces<true, true, true>(xp, vp, ref, 0.35, mu, modulus, f, eps);
    double scale = 0;
    for (int a = 0; a < 4; ++a)
      scale = std::max(scale, slow.force[a].norm());
    for (int a = 0; a < 4; ++a)
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(f[3 * a + c], slow.force[a][c], 1e-12 * scale);
    EXPECT_NEAR(J, slow.J, 1e-14);
    EXPECT_NEAR(eps, slow.eps_eq, 1e-14);
  }
  // The two bulk strains (of the shape change, of the volume change) differ on this F.
  const TetResponse printed = tet_response(xp, vp, ref, 0.35, 0.0, modulus, false);
  const TetResponse volumetric = tet_response(xp, vp, ref, 0.35, 0.0, modulus, true);
  EXPECT_GT((printed.cauchy - volumetric.cauchy).norm(), 1e-3 * printed.cauchy.norm());
}
