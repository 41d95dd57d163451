// The lumen contact effect (solid/effects/contact.*): the point-triangle kernel and the pair force
// with its reaction, no false contact on open, bent and nearly closed tubes, the depth of a
// squeezed tube's interpenetration on both sides, a dynamic closure through the solver, and the
// time-step limit of the penalty.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <ctime>
#include <numbers>

#include "solid/effects/contact.hpp"
#include "solid/effects/contact_kernels.hpp"
#include "solid/effects/external_pressure.hpp"
#include "solid/effects/registry.hpp"
#include "solid/mesh_ureter.hpp"
#include "solid/solid_solver.hpp"
#include "unit/solid/linear_wall.hpp"

namespace urosim::solid {
namespace {

TetMesh spec_tube(int around = 16, double length = 2.0, int along = 10) {
  TubeSpec t;
  t.inner_radius = 0.1;
  t.outer_radius = 0.25;
  t.length = length;
  t.around = around;
  t.through = 2;
  t.along = along;
  return generate_tube(t);
}

Contact make_contact(const SolidModel& model, const std::string& yaml) {
  return Contact(Node(YAML::Load(yaml), "solid.effects.0.contact"), model);
}

// A state whose positions are x (velocities zero), for driving the effect without the solver.
SolidState state_at(std::vector<double> x) {
  SolidState s;
  s.v.assign(x.size(), 0.0);
  s.f_ext.assign(x.size(), 0.0);
  s.x = std::move(x);
  return s;
}

std::vector<double> forces(Contact& c, const SolidState& s) {
  std::vector<double> f(s.x.size(), 0.0);
  c.add_forces(s, 0.0, 1.0, f);
  return f;
}

// (1) The kernel: a node below a tilted triangle, placed at known barycentrics and depth, is
// recovered to round-off; the pair force is k d A along the normal and the reaction, split by
// the barycentrics, cancels it: linear momentum to 1e-14 relative, and (unclamped weights) the
// moment about the origin to 1e-14 relative of |F| |x|.
TEST(ContactKernel, ProjectionForceAndReaction) {
  const Vec3 a(0.3, -0.2, 0.1), b(1.1, 0.05, 0.4), c(0.2, 0.9, -0.3);
  const Vec3 cr = (b - a).cross(c - a);
  const Vec3 n = cr.normalized();
  const std::array<double, 3> w{0.5, 0.2, 0.3};
  const double depth = 0.013;
  const Vec3 x = w[0] * a + w[1] * b + w[2] * c - depth * n;
  const PointTriangle pt = project_point(x, a, b, c, n, cr.norm(), 0.02);
  EXPECT_NEAR(pt.d, -depth, 1e-15);
  for (int j = 0; j < 3; ++j)
    EXPECT_NEAR(pt.w[j], w[j], 1e-14);
  EXPECT_TRUE(pt.inside);
  // The per-face frame the node loop uses gives the same d and barycentrics.
  double frame[12];
  face_frame(a, b, c, n, cr.norm(), frame);
  EXPECT_NEAR(frame_dot(frame, x), pt.d, 1e-15);
  EXPECT_NEAR(frame_dot(frame + 4, x), pt.w[1], 1e-14);
  EXPECT_NEAR(frame_dot(frame + 8, x), pt.w[2], 1e-14);

  const double k = 2.5e6, area = 0.004;
  std::array<Vec3, 4> f;
  const auto rw = reaction_weights(pt.w);
  pair_forces(k, -pt.d, area, n, rw, f);
  const double fmag = k * depth * area;
  EXPECT_NEAR(f[0].norm(), fmag, 1e-12 * fmag);
  EXPECT_NEAR(f[0].dot(n), fmag, 1e-12 * fmag);  // out of the face's solid
  const Vec3 sum = f[0] + f[1] + f[2] + f[3];
  EXPECT_LT(sum.norm(), 1e-14 * fmag);
  for (int j = 0; j < 3; ++j)
    EXPECT_NEAR(f[1 + j].dot(n), -w[j] * fmag, 1e-12 * fmag);
  const Vec3 moment = x.cross(f[0]) + a.cross(f[1]) + b.cross(f[2]) + c.cross(f[3]);
  EXPECT_LT(moment.norm(), 1e-14 * fmag * x.norm() * 10);

  // Outside by more than the tolerance: rejected; just outside: accepted, weights clamped.
  const Vec3 out = -0.05 * a + 0.6 * b + 0.45 * c;
  EXPECT_FALSE(project_point(out, a, b, c, n, cr.norm(), 0.02).inside);
  const Vec3 edge = -0.01 * a + 0.6 * b + 0.41 * c + 0.001 * n;
  const PointTriangle pe = project_point(edge, a, b, c, n, cr.norm(), 0.02);
  EXPECT_TRUE(pe.inside);
  const auto we = reaction_weights(pe.w);
  EXPECT_EQ(we[0], 0.0);
  EXPECT_NEAR(we[0] + we[1] + we[2], 1.0, 1e-15);
}

// Two tetrahedra, A's top face (z = 0, normal +z) and B's smaller bottom face (z = 0.1, normal
// -z), both in face set "lumen" (normals out of each solid).
TetMesh two_faces() {
  TetMesh m;
  m.x = {0,   0,   0,   1,   0,   0,   0,   1,   0,   0.2,  0.2,  -1,    // A: top face 0 1 2
         0.2, 0.2, 0.1, 0.4, 0.2, 0.1, 0.2, 0.4, 0.1, 0.25, 0.25, 1.1};  // B: bottom face 4 6 5
  m.tets = {{0, 2, 1, 3}, {4, 5, 6, 7}};
  m.face_sets["lumen"] = {{0, 1, 2}, {4, 6, 5}};
  return m;
}

// Two tetrahedra, A's top face (z = 0, normal +z) and B's smaller bottom face (normal -z) in one
// face set; B's face is lowered into A by a known depth. Only B's three nodes pair (A's nodes
// project outside B's face): each gets (k_n / 2) depth A_node along +z, A's face nodes the
// reaction; the total force is zero to 1e-14 relative, and the outputs add up.
TEST(ContactEffect, TwoFacesPenaltyAndOutputs) {
  const TetMesh m = two_faces();
  for (const auto& t : m.tets) {  // right-handed
    const Vec3 p0(&m.x[3 * t[0]]), p1(&m.x[3 * t[1]]), p2(&m.x[3 * t[2]]), p3(&m.x[3 * t[3]]);
    ASSERT_GT((p1 - p0).cross(p2 - p0).dot(p3 - p0), 0);
  }
  const SolidModel model(m, linear_wall(0.0));
  Contact c = make_contact(model, "{max_depth: 0.05 cm}");
  EXPECT_EQ(c.nodes().size(), 6u);

  auto x = m.x;
  const double depth = 0.01;
  for (int v : {4, 5, 6})
    x[3 * v + 2] = -depth;
  const auto f = forces(c, state_at(x));
  const double area_b = 0.5 * 0.2 * 0.2;
  const double fnode = 0.5 * c.penalty_stiffness() * depth * area_b / 3;
  EXPECT_EQ(c.num_pairs(), 3);
  for (int v : {4, 5, 6}) {
    EXPECT_NEAR(f[3 * v + 2], fnode, 1e-12 * fnode);
    EXPECT_NEAR(std::hypot(f[3 * v], f[3 * v + 1]), 0.0, 1e-12 * fnode);
  }
  Vec3 total = Vec3::Zero();
  double total_mag = 0;
  for (int v = 0; v < 8; ++v) {
    total += Vec3(&f[3 * v]);
    total_mag += Vec3(&f[3 * v]).norm();
  }
  EXPECT_LT(total.norm(), 1e-14 * total_mag);
  EXPECT_NEAR(c.min_signed_gap(), -depth, 1e-15);
  EXPECT_NEAR(c.contact_energy(),
              3 * 0.5 * 0.5 * c.penalty_stiffness() * depth * depth * area_b / 3,
              1e-12 * c.contact_energy());
  EXPECT_NEAR(c.total_force(), total_mag, 1e-12 * total_mag);
  EXPECT_NEAR(c.pair_force(), 3 * fnode, 1e-12 * fnode);
  EXPECT_NEAR(c.total_force(), 2 * c.pair_force(), 1e-12 * fnode);
  double face_sum = 0;
  for (double v : c.face_force())
    face_sum += v;
  EXPECT_NEAR(face_sum, c.total_force(), 1e-12 * c.total_force());
  // B's node pressure is its force over its current tributary area.
  EXPECT_NEAR(c.node_pressure()[3], fnode / (area_b / 3), 1e-9 * fnode / area_b);

  // Lifted clear: no pair, no force.
  for (int v : {4, 5, 6})
    x[3 * v + 2] = 0.001;
  const auto f0 = forces(c, state_at(x));
  EXPECT_EQ(c.num_pairs(), 0);
  EXPECT_NEAR(c.min_signed_gap(), 0.001, 1e-15);
  for (double v : f0)
    EXPECT_EQ(v, 0.0);
  std::map<std::string, double> r;
  c.results(r);
  EXPECT_EQ(r.at("contact_pairs_max"), 3);
  EXPECT_NEAR(r.at("contact_min_signed_gap_cm"), -depth, 1e-15);
}

// Contact damping on the same pair: B's nodes approaching A's face at 1 cm/s get c = damping x
// 2 sqrt((k_n / 2) A_i m_i / 2) more; separating, less, and never a pull (clamped at zero); the
// pair still sums to zero; the penalty's step shrinks by sqrt(1 + d^2) - d.
TEST(ContactEffect, DampingOpposesTheNormalVelocityAndNeverPulls) {
  const TetMesh m = two_faces();
  const SolidModel model(m, linear_wall(0.0));
  const double d = 0.3;
  Contact plain = make_contact(model, "{max_depth: 0.05 cm}");
  Contact damped = make_contact(model, "{max_depth: 0.05 cm, damping: 0.3}");
  EXPECT_NEAR(damped.penalty_time_step() / plain.penalty_time_step(), std::sqrt(1 + d * d) - d,
              1e-14);
  auto x = m.x;
  const double depth = 0.01;
  for (int v : {4, 5, 6})
    x[3 * v + 2] = -depth;
  SolidState s = state_at(x);
  for (int v : {4, 5, 6})
    s.v[3 * v + 2] = -1.0;  // approaching A's face (its normal is +z)
  const auto f = forces(damped, s);
  const double area_b = 0.5 * 0.2 * 0.2, k = 0.5 * damped.penalty_stiffness();
  const double spring = k * depth * area_b / 3;
  double total = 0, total_mag = 0;
  for (int v : {4, 5, 6}) {
    const double c = d * 2 * std::sqrt(k * area_b / 3 * 0.5 * model.mass()[v]);
    EXPECT_NEAR(f[3 * v + 2], spring + c * 1.0, 1e-12 * spring);
  }
  for (int v = 0; v < 8; ++v) {
    total += f[3 * v + 2];
    total_mag += std::abs(f[3 * v + 2]);
  }
  EXPECT_LT(std::abs(total), 1e-14 * total_mag);
  for (int v : {4, 5, 6})
    s.v[3 * v + 2] = 1e6;  // leaving fast: the damping would pull; the force is clamped at zero
  const auto g = forces(damped, s);
  for (double v : g)
    EXPECT_EQ(v, 0.0);
}

// (2) No false contact: the undeformed tube, the tube bent into a half circle of 0.6 cm radius
// (the lumen's inner side of the bend compressed 21%, outer stretched 16%), and the tube flattened
// until its lumen's opposite sides are half max_depth apart (they face each other but do not
// touch): zero pairs everywhere; the flattened one reports its gap.
TEST(ContactEffect, NoFalseContact) {
  const SolidModel model(spec_tube(), linear_wall(0.0));
  Contact c = make_contact(model, "{surface: inner}");
  const auto& X = model.mesh().x;
  auto f = forces(c, state_at(X));
  EXPECT_EQ(c.num_pairs(), 0);
  EXPECT_TRUE(std::isinf(c.min_signed_gap()));

  auto bent = X;
  const double rb = 0.6, length = 2.0;
  for (std::size_t i = 0; i < X.size(); i += 3) {
    const double phi = std::numbers::pi * X[i + 2] / length;
    bent[i] = (rb + X[i]) * std::cos(phi);
    bent[i + 2] = (rb + X[i]) * std::sin(phi);
  }
  f = forces(c, state_at(bent));
  EXPECT_EQ(c.num_pairs(), 0);
  for (double v : f)
    EXPECT_EQ(v, 0.0);

  auto flat = X;
  const double gap = 0.5 * c.max_depth(), s = gap / 0.2;
  for (std::size_t i = 1; i < X.size(); i += 3)
    flat[i] = s * X[i];
  forces(c, state_at(flat));
  EXPECT_EQ(c.num_pairs(), 0);
  std::printf("flattened lumen: gap %.4e cm, min signed gap %.4e cm, max_depth %.4e cm\n", gap,
              c.min_signed_gap(), c.max_depth());
  // The flat sides face each other across `gap` (nodes at x = 0 see the chord of the other side,
  // within 2% of it); near the folds of the flattened ellipse they come closer, but never cross.
  EXPECT_GT(c.min_signed_gap(), 0);
  EXPECT_LE(c.min_signed_gap(), gap * (1 + 1e-12));
  for (std::size_t i = 0; i < c.nodes().size(); ++i)
    if (std::abs(X[3 * c.nodes()[i]]) < 0.01) {
      EXPECT_GT(c.node_gap()[i], 0.98 * gap);
      EXPECT_LE(c.node_gap()[i], gap * (1 + 1e-12));
    }
}

// The thesis's Mesh 4 ureter (star lumen of 2 mm^2 with 5 tips in a 0.25 cm circle): its folds
// and tips, undeformed, are no contact.
TEST(ContactEffect, NoFalseContactOnStarLumen) {
  const SolidModel model(generate_ureter(UreterMeshSpec{}), linear_wall(0.0));
  Contact c = make_contact(model, "{}");
  forces(c, state_at(model.mesh().x));
  EXPECT_EQ(c.num_pairs(), 0);
  EXPECT_GT(c.min_signed_gap(), 0);
}

// The squeezed lumen: its top and bottom sides pushed flat through each other by a known depth
// in the middle (|x| <= 0.05 cm) of a flattened section, blending into the flattened ellipse
// towards the sides. Every node of the middle column on both sides finds the other side at
// d = -depth (1e-12 cm); both sides pair; the force on the tube sums to zero (1e-13 relative);
// candidate lists reused after a small move give the same forces as a fresh search, bit for bit.
std::vector<double> squeeze(const std::vector<double>& X, const std::vector<int>& inner, double s,
                            double depth) {
  auto x = X;
  for (int v : inner) {
    const double xv = X[3 * v], yv = X[3 * v + 1];
    const double u = std::clamp((std::abs(xv) - 0.05) / 0.04, 0.0, 1.0);
    const double b = 1 - u * u * (3 - 2 * u);  // 1 in the middle, 0 beyond |x| = 0.09
    x[3 * v + 1] = (yv > 0 ? 1 : -1) * ((1 - b) * s * std::abs(yv) - b * 0.5 * depth);
  }
  return x;
}

TEST(ContactEffect, SqueezedLumenFindsBothSides) {
  const SolidModel model(spec_tube(), linear_wall(0.0));
  Contact c = make_contact(model, "{surface: inner}");
  const auto& X = model.mesh().x;
  const auto& inner = model.mesh().node_sets.at("inner");
  const double depth = 0.3 * c.max_depth();
  const auto x = squeeze(X, inner, 0.3, depth);
  const auto f = forces(c, state_at(x));
  int top = 0, bottom = 0, middle = 0;
  const auto nodes = c.nodes();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const int v = nodes[i];
    const double gap = c.node_gap()[i];
    if (gap < 0) (X[3 * v + 1] > 0 ? top : bottom)++;
    if (std::abs(X[3 * v]) < 0.01) {
      ++middle;
      EXPECT_NEAR(gap, -depth, 1e-12) << "node " << v;
    }
    EXPECT_GE(gap, -depth * (1 + 1e-9));
    if (std::abs(X[3 * v]) > 0.09) {
      EXPECT_EQ(c.node_pressure()[i], 0.0);
    }
  }
  std::printf("squeezed lumen: %d pairs (%d top, %d bottom), %d middle nodes, depth %.3e cm\n",
              c.num_pairs(), top, bottom, middle, depth);
  EXPECT_EQ(middle, 2 * 11);
  EXPECT_GT(top, 0);
  EXPECT_GT(bottom, 0);
  EXPECT_EQ(c.num_pairs(), top + bottom);
  EXPECT_NEAR(c.min_signed_gap(), -depth, 1e-12);
  Vec3 total = Vec3::Zero();
  double mag = 0;
  for (std::size_t i = 0; i < f.size(); i += 3) {
    total += Vec3(&f[i]);
    mag += Vec3(&f[i]).norm();
  }
  EXPECT_GT(mag, 0);
  EXPECT_LT(total.norm(), 1e-13 * mag);

  // Reuse: c2 builds its lists at a slightly different squeeze, then steps to x without a rebuild.
  Contact c2 = make_contact(model, "{surface: inner}");
  forces(c2, state_at(squeeze(X, inner, 0.3, 0.9 * depth)));
  const long builds = c2.search().rebuilds();
  const auto f2 = forces(c2, state_at(x));
  EXPECT_EQ(c2.search().rebuilds(), builds);
  EXPECT_EQ(f2, f);

  // A moving squeeze: the top side slides across the bottom (0.0015 cm a step in x, 0.002 in z)
  // and tilts (0.002 rad a step about x): lists kept across steps, rebuilt when
  // the skin or the turn runs out, give bit for bit the forces of a fresh search at every step.
  Contact kept = make_contact(model, "{surface: inner}");
  const long builds_before = kept.search().rebuilds();
  for (int k = 0; k < 60; ++k) {
    auto xk = squeeze(X, inner, 0.3, depth * (1 + 0.3 * std::sin(0.3 * k)));
    for (int v : inner)
      if (X[3 * v + 1] > 0) {
        xk[3 * v] += 0.0015 * k;
        xk[3 * v + 1] += 0.002 * k * (X[3 * v + 2] - 1.0);
        xk[3 * v + 2] += 0.002 * k;
      }
    const SolidState sk = state_at(xk);
    Contact fresh = make_contact(model, "{surface: inner}");
    ASSERT_EQ(forces(kept, sk), forces(fresh, sk)) << "step " << k;
    EXPECT_EQ(kept.num_pairs(), fresh.num_pairs());
  }
  const long kept_builds = kept.search().rebuilds() - builds_before;
  std::printf("moving squeeze: %ld rebuilds in 60 steps\n", kept_builds);
  EXPECT_GT(kept_builds, 1);
  EXPECT_LT(kept_builds, 50);
}

// (4) Dynamic closure through the solver: the free tube pinched between two "fingers", 20000 Ba
// on the outer faces with |x| < 0.1 cm and |y| > 0.12 cm at rest (a ring under opposite line
// loads closes stably; a uniform external pressure would snap through past buckling), ramped over
// 30 ms, E = 50000 Ba, nu 0.35, 0.5 P, and mass damping 1500/s (about critical for the pinch
// mode) so that the state is steady at 80 ms. The lumen closes (pairs found); the deepest
// penetration over the run stays within 5% of the 0.15 cm wall; everything stays finite; doubling
// the penalty changes the steady total contact force by less than 10% (the contact carries the
// load, whatever the penalty).
struct PinchResult {
  double total_force, min_gap, min_gap_run, dt, dt_wall;
  int pairs;
  double factor;  // k_n / (E / h_min)
};

PinchResult pinch(const std::string& penalty) {
  TetMesh mesh = spec_tube(16, 1.0, 5);
  for (const auto& t : mesh.face_sets.at("outer")) {
    double x = 0, y = 0;
    for (int v : t) {
      x += mesh.x[3 * v] / 3;
      y += mesh.x[3 * v + 1] / 3;
    }
    if (std::abs(x) < 0.1 && std::abs(y) > 0.12) mesh.face_sets["pinch"].push_back(t);
  }
  const SolidModel model(std::move(mesh), linear_wall(0.5));
  std::vector<std::unique_ptr<SolidEffect>> fx;
  fx.push_back(std::make_unique<ExternalPressure>(
      Node(YAML::Load("{sets: [pinch], pressure: 20000 Ba, ramp: 30 ms}"), "e.0"), model));
  auto contact = std::make_unique<Contact>(
      Node(YAML::Load("{surface: inner, penalty: " + penalty + "}"), "e.1"), model);
  Contact* c = contact.get();
  fx.push_back(std::move(contact));
  const double mass_damping = 1500;
  const double dt = 0.9 * std::min(model.stable_time_step(mass_damping), c->stable_time_step());
  SolidSolver solver(model, std::move(fx), dt);
  solver.set_mass_damping(mass_damping);
  const long steps = static_cast<long>(0.08 / dt);
  for (long k = 0; k < steps; ++k)
    solver.step();
  for (double v : solver.state().x)
    EXPECT_TRUE(std::isfinite(v));
  std::map<std::string, double> r;
  c->results(r);
  const double factor =
      c->penalty_stiffness() * model.min_altitude() / (2 * 1.35 * model.material().shear_modulus);
  return {c->total_force(),
          c->min_signed_gap(),
          r.at("contact_min_signed_gap_cm"),
          dt,
          model.stable_time_step(),
          c->num_pairs(),
          factor};
}

TEST(ContactEffect, DynamicClosureUnderPinch) {
  omp_set_num_threads(1);
  const PinchResult a = pinch("auto");
  const PinchResult b = pinch(std::to_string(2 * a.factor));
  std::printf(
      "pinch: penalty auto (%.2f E/h_min): %d pairs, total force %.4e dyn, min gap %.3e cm (run "
      "%.3e), dt %.3e s "
      "(wall %.3e)\n       twice that: %d pairs, total force %.4e dyn, min gap %.3e cm (run "
      "%.3e)\n",
      a.factor, a.pairs, a.total_force, a.min_gap, a.min_gap_run, a.dt, a.dt_wall, b.pairs,
      b.total_force, b.min_gap, b.min_gap_run);
  const double wall = 0.15;
  EXPECT_GT(a.pairs, 10);
  EXPECT_GT(b.pairs, 10);
  EXPECT_GT(a.min_gap_run, -0.05 * wall);
  EXPECT_GT(b.min_gap_run, -0.05 * wall);
  EXPECT_LT(std::abs(b.total_force / a.total_force - 1), 0.1);
}

// (5) The penalty's own step scales as 1 / sqrt(penalty) (to round-off); the combined step is
// below the wall's and decreases with the penalty; penalty auto keeps 75% of the undamped wall's
// step (1e-12) and, on a damped wall, more.
TEST(ContactEffect, TimeStepFollowsPenalty) {
  const SolidModel model(spec_tube(), linear_wall(0.5));
  const double wall = model.stable_time_step();
  const Contact c1 = make_contact(model, "{surface: inner, penalty: 1}");
  double last = wall;
  std::printf("penalty  dt_contact/dt_wall  dt/dt_wall\n");
  for (double p : {0.25, 1.0, 4.0, 16.0}) {
    Contact c = make_contact(model, "{surface: inner, penalty: " + std::to_string(p) + "}");
    EXPECT_NEAR(c.penalty_time_step() * std::sqrt(p), c1.penalty_time_step(),
                1e-12 * c1.penalty_time_step());
    EXPECT_LT(c.stable_time_step(), last);
    last = c.stable_time_step();
    std::printf("%7.2f  %18.3f  %10.3f\n", p, c.penalty_time_step() / wall,
                c.stable_time_step() / wall);
  }
  const Contact damped = make_contact(model, "{surface: inner}");
  EXPECT_GT(damped.stable_time_step(), 0.75 * wall);
  const SolidModel undamped_model(spec_tube(), linear_wall(0.0));
  const Contact c = make_contact(undamped_model, "{surface: inner}");
  EXPECT_NEAR(c.stable_time_step() / undamped_model.stable_time_step(), 0.75, 1e-12);
  std::printf("auto: k_n %.4e Ba/cm = %.3f E/h_min\n", c.penalty_stiffness(),
              c.penalty_stiffness() / c1.penalty_stiffness());
}

// (6) Mass scaling leaves the auto penalty as it is (it is the mesh's and the wall's) and lifts
// its step with the wall's: scaled to 4x the wall's limit, the surface nodes weigh 4.4x or more, so
// the penalty's own step and the combined one more than double.
TEST(ContactEffect, MassScalingKeepsThePenaltyAndLiftsItsStep) {
  const SolidModel plain(spec_tube(), linear_wall(0.0));
  SolidModel scaled(spec_tube(), linear_wall(0.0));
  scaled.scale_masses(4.0 * plain.stable_time_step(), 0.0, scaled.material().shear_modulus);
  double least_gain = 1e300;
  for (int i = 0; i < plain.num_nodes(); ++i)
    least_gain = std::min(least_gain, scaled.mass()[i] / plain.mass()[i]);
  ASSERT_GT(least_gain, 4.0);
  const Contact a = make_contact(plain, "{surface: inner}");
  const Contact b = make_contact(scaled, "{surface: inner}");
  EXPECT_DOUBLE_EQ(b.penalty_stiffness(), a.penalty_stiffness());
  EXPECT_GT(b.penalty_time_step(), 2.0 * a.penalty_time_step());
  EXPECT_GT(b.stable_time_step(), 2.0 * a.stable_time_step());
}

// Above 4000 surface nodes the per-node loops run on threads: 1 and 2 threads give the same
// forces and outputs bit for bit (each node writes its own slots; sums run in node order).
TEST(ContactEffect, ThreadsGiveTheSameBits) {
  const SolidModel model(spec_tube(64, 4.0, 63), linear_wall(0.0));
  const auto& inner = model.mesh().node_sets.at("inner");
  std::vector<std::vector<double>> f, p;
  std::vector<double> total;
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    Contact c = make_contact(model, "{surface: inner}");
    ASSERT_GE(c.nodes().size(), 4000u);
    const auto x = squeeze(model.mesh().x, inner, 0.3, 0.3 * c.max_depth());
    f.push_back(forces(c, state_at(x)));
    p.emplace_back(c.face_force().begin(), c.face_force().end());
    total.push_back(c.total_force());
    EXPECT_GT(c.num_pairs(), 0);
  }
  omp_set_num_threads(1);
  EXPECT_EQ(f[0], f[1]);
  EXPECT_EQ(p[0], p[1]);
  EXPECT_EQ(total[0], total[1]);
}

TEST(ContactEffect, RejectsBadKeys) {
  const SolidModel model(spec_tube(), linear_wall(0.0));
  EXPECT_THROW(make_contact(model, "{surface: inner, penalti: 2}"), InputError);
  EXPECT_THROW(make_contact(model, "{surface: inner, penalty: 0}"), InputError);
  EXPECT_THROW(make_contact(model, "{surface: inner, facing: 1.5}"), InputError);
  EXPECT_THROW(make_contact(model, "{}"), InputError);  // the tube has no face set "lumen"
  EXPECT_THROW(make_contact(model, "{surface: inner, offset: -1 mm}"), InputError);
  EXPECT_THROW(make_contact(model, "{surface: inner, max_depth: 0 cm}"), InputError);
  const Contact c = make_contact(
      model, "{surface: inner, penalty: 3, offset: 0.01 mm, max_depth: 0.1 mm, facing: -0.5}");
  EXPECT_NEAR(c.penalty_stiffness() * model.min_altitude(), 3 * 50000.0, 1e-9 * 50000);
  EXPECT_NEAR(c.offset(), 0.001, 1e-15);
  EXPECT_NEAR(c.max_depth(), 0.01, 1e-15);
  EXPECT_EQ(c.facing(), -0.5);
}

// The penalty's cost in time step and its penetration at 50 kPa on walls of about 0.17 cm (the
// 2 mm^2 lumen in the 0.25 cm circle): run with --gtest_also_run_disabled_tests.
TEST(ContactEffect, DISABLED_PenaltyReport) {
  WallMaterial fung = linear_wall(0.0);
  fung.table = ShearModulusTable::from_csv(std::string(UROSIM_SOURCE_DIR) +
                                           "/configs/materials/ureter_fung.csv");
  TubeSpec thin;
  thin.inner_radius = 0.08;
  thin.outer_radius = 0.25;
  thin.length = 6;
  thin.around = 30;
  thin.through = 2;
  thin.along = 9;
  struct Case {
    const char* name;
    TetMesh mesh;
  };
  std::vector<Case> cases;
  cases.push_back({"ureter mesh4 (star)", generate_ureter(UreterMeshSpec{})});
  cases.push_back({"tube 0.08/0.25 30x2x9", generate_tube(thin)});
  thin.through = 4;
  thin.around = 48;
  thin.along = 60;
  cases.push_back({"tube 0.08/0.25 48x4x60", generate_tube(thin)});
  for (const auto& cs : cases)
    for (const auto& [wall_name, wall] :
         {std::pair{"linear 5 kPa", linear_wall(1.0)}, std::pair{"Fung table", fung}}) {
      const SolidModel model(cs.mesh, wall);
      for (const std::string p : {"auto", "1", "3"}) {
        const Contact c =
            make_contact(model, "{penalty: " + p +
                                    (cs.mesh.face_sets.count("lumen") ? "}" : ", surface: inner}"));
        const double k_ref = 2 * 1.35 * wall.max_shear_modulus() / model.min_altitude();
        std::printf(
            "%-24s %-12s h_min %.4f cm penalty %-4s: k_n %.3e Ba/cm (%.2f E/h), dt/dt_wall %.3f, "
            "penetration at 50 kPa %.2e cm (%.2f%% of 0.17 cm, %.2f max_depth)\n",
            cs.name, wall_name, model.min_altitude(), p.c_str(), c.penalty_stiffness(),
            c.penalty_stiffness() / k_ref, c.stable_time_step() / model.stable_time_step(),
            5e5 / c.penalty_stiffness(), 100 * 5e5 / c.penalty_stiffness() / 0.17,
            5e5 / c.penalty_stiffness() / c.max_depth());
      }
    }
}

// Cost per step at about 1,000 and 10,000 surface nodes (a closed tube, every node in contact
// range): run with --gtest_also_run_disabled_tests.
TEST(ContactEffect, DISABLED_CostPerStep) {
  omp_set_num_threads(1);
  // Process CPU time, not wall time: the machine is shared.
  auto ns_since = [](std::clock_t t0) {
    return 1e9 * static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
  };
  for (auto [around, along] : {std::pair{32, 30}, std::pair{100, 99}}) {
    const SolidModel model(spec_tube(around, 10.0, along), linear_wall(0.0));
    const auto& inner = model.mesh().node_sets.at("inner");
    for (const bool closed : {false, true}) {
      Contact c = make_contact(model, "{surface: inner}");
      const auto x =
          closed ? squeeze(model.mesh().x, inner, 0.3, 0.3 * c.max_depth()) : model.mesh().x;
      const SolidState s = state_at(x);
      std::vector<double> f(x.size());
      auto t0 = std::clock();
      c.add_forces(s, 0, 1, f);  // builds the lists
      const double first = ns_since(t0);
      const int reps = 300;
      t0 = std::clock();
      for (int k = 0; k < reps; ++k)
        c.add_forces(s, 0, 1, f);
      const double ns = ns_since(t0) / reps;
      // Every step a rebuild: alternate with a copy moved rigidly by a whole skin.
      SolidState moved = s;
      for (std::size_t i = 0; i < moved.x.size(); i += 3)
        moved.x[i] += c.search().options().skin;
      const long builds = c.search().rebuilds();
      t0 = std::clock();
      for (int k = 0; k < reps / 10; ++k)
        c.add_forces(k % 2 ? s : moved, 0, 1, f);
      const double ns_rebuild = ns_since(t0) / (reps / 10);
      EXPECT_EQ(c.search().rebuilds() - builds, reps / 10);
      std::printf(
          "%-6s %zu surface nodes, %zu candidates, %d pairs: %.0f ns per step (%.1f per node); "
          "first step %.0f ns, a step with a rebuild %.0f ns\n",
          closed ? "closed" : "open", c.nodes().size(), c.search().num_candidates(), c.num_pairs(),
          ns, ns / c.nodes().size(), first, ns_rebuild);
    }
  }
}

}  // namespace
}  // namespace urosim::solid
