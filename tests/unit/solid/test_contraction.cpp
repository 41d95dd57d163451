// The contraction effect (thesis 5.3 with errata.md "Chapter 5") on the generated tube, whose
// rings are its z layers: which rings a window loads, the size and direction of the loads of
// both distributions, the time-window trapezoid (Eq 5.15), retrograde and delayed waves, the
// removal of each section's resultant, the load factor, and the errors naming their keys.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <set>

#include "common/error.hpp"
#include "solid/effects/registry.hpp"
#include "unit/solid/linear_wall.hpp"

namespace urosim::solid {
namespace {

// inner 0.1, outer 0.25, length 6, 12 layers: rings every 0.5 cm at z = 0, 0.5, ..., 6.
TubeSpec tube_spec() {
  TubeSpec s;
  s.inner_radius = 0.1;
  s.outer_radius = 0.25;
  s.length = 6.0;
  s.around = 16;
  s.through = 2;
  s.along = 12;
  return s;
}

struct Fixture {
  TubeSpec spec = tube_spec();
  SolidModel model{generate_tube(spec), linear_wall(0.2)};
  const TetMesh& mesh() const { return model.mesh(); }
  // The node of grid position (theta, r, z) as generate_tube numbers it.
  int node(int it, int ir, int iz) const {
    return (iz * (spec.through + 1) + ir) * spec.around + it;
  }
};

std::unique_ptr<SolidEffect> contraction(const SolidModel& model, const std::string& yaml) {
  const Node node(YAML::Load(yaml), "solid.effects.0.contraction");
  return make_solid_effect("contraction", node, model);
}

std::vector<double> forces(SolidEffect& e, const std::vector<double>& x, double t,
                           double load_factor = 1.0) {
  SolidState s;
  s.x = x;
  std::vector<double> f(x.size(), 0.0);
  e.add_forces(s, t, load_factor, f);
  return f;
}

Vec3 at(const std::vector<double>& f, int n) {
  return {f[3 * n], f[3 * n + 1], f[3 * n + 2]};
}

// The rings with any loaded node.
std::set<int> loaded_rings(const TetMesh& mesh, const std::vector<double>& f) {
  std::set<int> out;
  for (std::size_t k = 0; k < mesh.rings.size(); ++k)
    for (int n : mesh.rings[k].nodes)
      if (at(f, n).norm() > 0) out.insert(static_cast<int>(k));
  return out;
}

std::set<int> range(int first, int last) {
  std::set<int> s;
  for (int k = first; k <= last; ++k)
    s.insert(k);
  return s;
}

void expect_input_error(const std::function<void()>& f, const std::vector<std::string>& fragments) {
  try {
    f();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    for (const auto& frag : fragments)
      EXPECT_NE(msg.find(frag), std::string::npos) << "lacks '" << frag << "': " << msg;
  }
}

TEST(TubeRings, OneRingPerLayerWithOuterAndLumenInThetaOrder) {
  const Fixture fx;
  const auto& m = fx.mesh();
  ASSERT_EQ(m.rings.size(), std::size_t(fx.spec.along + 1));
  std::vector<int> seen(m.num_nodes(), 0);
  for (int k = 0; k <= fx.spec.along; ++k) {
    const MeshRing& r = m.rings[k];
    EXPECT_DOUBLE_EQ(r.arc_length, 0.5 * k);
    EXPECT_EQ(r.centre, (std::array<double, 3>{0, 0, 0.5 * k}));
    EXPECT_EQ(r.tangent, (std::array<double, 3>{0, 0, 1}));
    EXPECT_EQ(r.nodes.size(), std::size_t(fx.spec.around * (fx.spec.through + 1)));
    EXPECT_TRUE(std::is_sorted(r.nodes.begin(), r.nodes.end()));
    for (int n : r.nodes) {
      EXPECT_EQ(m.x[3 * n + 2], r.arc_length);
      ++seen[n];
    }
    ASSERT_EQ(r.outer.size(), std::size_t(fx.spec.around));
    ASSERT_EQ(r.lumen.size(), std::size_t(fx.spec.around));
    for (int j = 0; j < fx.spec.around; ++j) {
      const double theta = 2 * std::numbers::pi * j / fx.spec.around;
      for (auto [n, radius] : {std::pair{r.outer[j], 0.25}, std::pair{r.lumen[j], 0.1}}) {
        EXPECT_NEAR(m.x[3 * n], radius * std::cos(theta), 1e-14);
        EXPECT_NEAR(m.x[3 * n + 1], radius * std::sin(theta), 1e-14);
        EXPECT_EQ(m.x[3 * n + 2], r.arc_length);
      }
      EXPECT_EQ(r.lumen[j], fx.node(j, 0, k));  // the same lumen column j on every ring
    }
  }
  for (int n = 0; n < m.num_nodes(); ++n)
    EXPECT_EQ(seen[n], 1) << "node " << n << " in " << seen[n] << " rings";
}

// At t = 0.9 s the front is at 3.5 x 0.9 = 3.15 cm: the 3 cm window [0.15, 3.15] holds the rings
// at 0.5 ... 3.0 cm (1 ... 6), none on its edges.
TEST(Contraction, ConstantWindowLoadsExactlyTheRingsInsideWithTheOuterTraction) {
  const Fixture fx;
  const double p = 1000.0;
  auto e = contraction(fx.model, "{model: constant_window, pressure: 1000 Ba}");
  const auto f = forces(*e, fx.mesh().x, 0.9);
  EXPECT_EQ(loaded_rings(fx.mesh(), f), range(1, 6));

  // Only the outer nodes carry the traction; their total is p x the faceted outer area of the
  // loaded rings' bands: each interior ring gets half of the strips on either side, perimeter P
  // (a polygon of 16 sides) x dz (the quads are planar rectangles, so this is exact).
  const std::set<int> outer(fx.mesh().node_sets.at("outer").begin(),
                            fx.mesh().node_sets.at("outer").end());
  double total = 0;
  for (int k = 1; k <= 6; ++k) {
    Vec3 resultant = Vec3::Zero();
    double ring_total = 0;
    for (int n : fx.mesh().rings[k].nodes) {
      const Vec3 fn = at(f, n), X(&fx.mesh().x[3 * n]);
      if (!outer.count(n)) {
        EXPECT_EQ(fn.norm(), 0.0) << "inner node " << n;
        continue;
      }
      ASSERT_GT(fn.norm(), 0) << n;
      EXPECT_LE(std::abs(fn[2]), 1e-14 * fn.norm()) << n;  // no axial part on the straight tube
      // radial and inward: parallel to -(x, y)
      EXPECT_LE(std::abs(fn[0] * X[1] - fn[1] * X[0]), 1e-12 * fn.norm() * 0.25) << n;
      EXPECT_LT(fn[0] * X[0] + fn[1] * X[1], 0) << n;
      resultant += fn;
      ring_total += fn.norm();
    }
    EXPECT_LE(resultant.norm(), 1e-10 * ring_total) << "ring " << k;  // zero by symmetry
    total += ring_total;
  }
  const double P = 16 * 2 * 0.25 * std::sin(std::numbers::pi / 16), dz = 0.5;
  EXPECT_NEAR(total / (p * 6 * P * dz), 1.0, 1e-12);

  std::map<std::string, double> r;
  e->results(r);
  EXPECT_EQ(e->label(), "contraction");
  EXPECT_DOUBLE_EQ(r.at("contraction_pressure_Ba"), 1000.0);
  EXPECT_DOUBLE_EQ(r.at("contraction_force_per_node_dyn"), 1000.0 * 0.025);
  EXPECT_NEAR(r.at("contraction_peak_load_dyn") / total, 1.0, 1e-12);
}

TEST(Contraction, ThesisAllNodesGivesEveryNodeOfTheSectionTheForcePerNode) {
  const Fixture fx;
  auto e = contraction(fx.model,
                       "{name: A, model: constant_window, force_per_node: 1200 dyn, "
                       "distribution: thesis_all_nodes}");
  const auto f = forces(*e, fx.mesh().x, 0.9);
  EXPECT_EQ(loaded_rings(fx.mesh(), f), range(1, 6));
  for (int k = 1; k <= 6; ++k)
    for (int n : fx.mesh().rings[k].nodes) {
      const Vec3 fn = at(f, n), X(&fx.mesh().x[3 * n]);
      EXPECT_NEAR(fn.norm(), 1200.0, 1200.0 * 1e-12) << n;
      EXPECT_LE(std::abs(fn[2]), 1e-14 * fn.norm()) << n;
      EXPECT_LE(std::abs(fn[0] * X[1] - fn[1] * X[0]), 1e-12 * fn.norm() * 0.25) << n;
      EXPECT_LT(fn[0] * X[0] + fn[1] * X[1], 0) << n;
    }
  std::map<std::string, double> r;
  e->results(r);
  EXPECT_EQ(e->label(), "contraction A");
  EXPECT_NEAR(r.at("contraction_A_pressure_Ba"), 48000.0, 48000.0 * 1e-12);  // 1200 / 0.025
  EXPECT_NEAR(r.at("contraction_A_force_per_node_dyn"), 1200.0, 1200.0 * 1e-12);
  EXPECT_DOUBLE_EQ(r.at("contraction_A_length"), 3.0);
}

// Retrograde from the default start (the mesh's end, 6 cm): at 0.9 s the window is
// [2.85, 5.85], the rings 6 ... 11, the mirror images of 1 ... 6.
TEST(Contraction, RetrogradeMirrorsAntegrade) {
  const Fixture fx;
  for (const char* distribution : {"thesis_all_nodes", "outer_traction"}) {
    const std::string common = std::string("model: constant_window, pressure: 1000 Ba, ") +
                               "distribution: " + distribution;
    auto ante = contraction(fx.model, "{" + common + "}");
    auto retro = contraction(fx.model, "{" + common + ", direction: retrograde}");
    const auto fa = forces(*ante, fx.mesh().x, 0.9), fr = forces(*retro, fx.mesh().x, 0.9);
    EXPECT_EQ(loaded_rings(fx.mesh(), fr), range(6, 11)) << distribution;
    for (int k = 0; k <= 12; ++k) {
      // The Kuhn split's diagonals do not mirror, so per-node tributary areas differ between
      // mirrored outer nodes; per node for all nodes, per ring for the traction.
      double sa = 0, sr = 0;
      for (int ir = 0; ir <= 2; ++ir)
        for (int it = 0; it < 16; ++it) {
          const Vec3 a = at(fa, fx.node(it, ir, k)), b = at(fr, fx.node(it, ir, 12 - k));
          sa += a.norm();
          sr += b.norm();
          if (std::string(distribution) == "thesis_all_nodes") {
            EXPECT_LE((a - b).norm(), 1e-12 * 25.0) << k << " " << it << " " << ir;
          }
        }
      EXPECT_NEAR(sa, sr, 1e-12 * std::max(sa, 1.0)) << distribution << " ring " << k;
    }
  }
}

TEST(Contraction, StartTimeStartAndEndPlaceTheWave) {
  const Fixture fx;
  const auto& x = fx.mesh().x;
  auto now = contraction(fx.model, "{model: constant_window, pressure: 1000 Ba}");
  auto later =
      contraction(fx.model, "{model: constant_window, pressure: 1000 Ba, start_time: 0.5 s}");
  EXPECT_TRUE(loaded_rings(fx.mesh(), forces(*later, x, 0.4)).empty());
  EXPECT_EQ(loaded_rings(fx.mesh(), forces(*later, x, 0.5)), range(0, 0));  // the front at start
  const auto f0 = forces(*now, x, 0.9), f1 = forces(*later, x, 1.4);
  EXPECT_EQ(loaded_rings(fx.mesh(), f1), range(1, 6));
  for (std::size_t i = 0; i < f0.size(); ++i)
    EXPECT_NEAR(f0[i], f1[i], 1e-12 * 25.0);

  // start 1 cm: the window [1.15, 4.15] at 0.9 s; end 2.2 cm cuts it at 2 cm.
  auto shifted = contraction(fx.model, "{model: constant_window, pressure: 1000 Ba, start: 1 cm}");
  EXPECT_EQ(loaded_rings(fx.mesh(), forces(*shifted, x, 0.9)), range(3, 8));
  auto cut = contraction(fx.model, "{model: constant_window, pressure: 1000 Ba, end: 2.2 cm}");
  EXPECT_EQ(loaded_rings(fx.mesh(), forces(*cut, x, 0.9)), range(1, 4));
  // ... and the wave leaves through the end: at 2 s the window is [4, 7] beyond 2.2 cm.
  EXPECT_TRUE(loaded_rings(fx.mesh(), forces(*cut, x, 2.0)).empty());
}

// The time-window factor of ring k read off a node's force: |f| = p x area_per_node x g.
double factor(SolidEffect& e, const Fixture& fx, int k, double t) {
  const auto f = forces(e, fx.mesh().x, t);
  return at(f, fx.mesh().rings[k].nodes.front()).norm() / (1000.0 * 0.025);
}

double trapezoid(double tau, double window, double ramp) {
  return std::clamp(std::min(tau / ramp, (window - tau) / ramp), 0.0, 1.0);
}

TEST(Contraction, TimeWindowRampsHoldsAndReleasesEachRingInTurn) {
  const Fixture fx;
  auto e = contraction(fx.model,
                       "{model: time_window, pressure: 1000 Ba, distribution: thesis_all_nodes}");
  const double W = 2.3, r = 0.5 / 3.5;  // defaults: window 2.3 s, ramp = spacing / speed
  std::map<std::string, double> res;
  e->results(res);
  EXPECT_DOUBLE_EQ(res.at("contraction_window_s"), W);
  EXPECT_NEAR(res.at("contraction_ramp_s"), r, 1e-15);

  const int k = 4;
  const double tk = 2.0 / 3.5;  // ring 4 at 2 cm
  for (double tau : {-0.05, 0.3 * r, 0.7 * r, r + 0.1, 0.5 * W, W - 0.6 * r, W - 0.2 * r, W + 0.01})
    EXPECT_NEAR(factor(*e, fx, k, tk + tau), trapezoid(tau, W, r), 1e-12) << "tau " << tau;
  // Ring 5 goes through the same load one spacing / speed later.
  for (double t : {tk + 0.5 * r, tk + 1.0, tk + W - 0.5 * r})
    EXPECT_NEAR(factor(*e, fx, k + 1, t + r), factor(*e, fx, k, t), 1e-12) << "t " << t;
  EXPECT_GT(factor(*e, fx, k, tk + 0.5 * r), 0.4);  // the samples above do see a load
}

TEST(Contraction, TimeWindowLengthSetsTheWindowToLengthOverSpeed) {
  const Fixture fx;
  auto e = contraction(fx.model,
                       "{model: time_window, pressure: 1000 Ba, length: 3 cm, ramp: 0.1 s, "
                       "distribution: thesis_all_nodes}");
  std::map<std::string, double> res;
  e->results(res);
  const double W = 3.0 / 3.5, tk = 2.0 / 3.5;
  EXPECT_NEAR(res.at("contraction_window_s"), W, 1e-15);
  EXPECT_NEAR(factor(*e, fx, 4, tk + W - 0.05), 0.5, 1e-12);
  EXPECT_EQ(factor(*e, fx, 4, tk + W + 1e-3), 0.0);
}

// A state off the centre: nodes with x > 0 pushed out, everything moved in y. The constant window
// aims at the reference centres and the time window at the current ones; both are lopsided.
TEST(Contraction, RemoveNetForceZeroesEachSectionsResultant) {
  const Fixture fx;
  std::vector<double> x = fx.mesh().x;
  for (int n = 0; n < fx.mesh().num_nodes(); ++n) {
    if (x[3 * n] > 0) x[3 * n] *= 1.3;
    x[3 * n + 1] += 0.02;
  }
  for (const char* model : {"constant_window", "time_window"})
    for (const char* distribution : {"outer_traction", "thesis_all_nodes"}) {
      const std::string common =
          std::string("model: ") + model + ", pressure: 1000 Ba, distribution: " + distribution;
      auto keep = contraction(fx.model, "{" + common + "}");
      auto remove = contraction(fx.model, "{" + common + ", remove_net_force: true}");
      const auto fk = forces(*keep, x, 0.9), fr = forces(*remove, x, 0.9);
      const auto rings = loaded_rings(fx.mesh(), fk);
      ASSERT_FALSE(rings.empty());
      EXPECT_EQ(loaded_rings(fx.mesh(), fr), rings);
      for (int k : rings) {
        Vec3 rk = Vec3::Zero(), rr = Vec3::Zero();
        double magnitude = 0;
        for (int n : fx.mesh().rings[k].nodes) {
          rk += at(fk, n);
          rr += at(fr, n);
          magnitude += at(fk, n).norm();
        }
        EXPECT_GT(rk.norm(), 1e-3 * magnitude) << model << " " << distribution << " ring " << k;
        EXPECT_LE(rr.norm(), 1e-10 * magnitude) << model << " " << distribution << " ring " << k;
      }
    }
}

// Circular muscle squeezes the section: with the nodes of the loaded rings moved along the axis
// (a tilted ring, as in a bent ureter), the load still has no component along the tangent.
TEST(Contraction, LoadStaysInTheSectionPlaneWhenNodesMoveAxially) {
  const Fixture fx;
  std::vector<double> x = fx.mesh().x;
  for (int n = 0; n < fx.mesh().num_nodes(); ++n)
    x[3 * n + 2] += 0.05 * x[3 * n] + 0.01 * (x[3 * n + 1] > 0);
  for (const char* model : {"constant_window", "time_window"})
    for (const char* distribution : {"outer_traction", "thesis_all_nodes"}) {
      auto e =
          contraction(fx.model, std::string("{model: ") + model +
                                    ", pressure: 1000 Ba, distribution: " + distribution + "}");
      const auto f = forces(*e, x, 0.9);
      double largest = 0;
      for (int n = 0; n < fx.mesh().num_nodes(); ++n) {
        largest = std::max(largest, at(f, n).norm());
        EXPECT_LE(std::abs(f[3 * n + 2]), 1e-14 * at(f, n).norm()) << model << " " << n;
      }
      EXPECT_GT(largest, 0) << model << " " << distribution;
    }
}

TEST(Contraction, LoadFactorScalesLinearly) {
  const Fixture fx;
  for (const char* model : {"constant_window", "time_window"}) {
    auto e = contraction(
        fx.model, std::string("{model: ") + model + ", pressure: 1000 Ba, remove_net_force: true}");
    std::vector<double> x = fx.mesh().x;
    x[3 * fx.node(3, 2, 4)] += 0.01;  // break the symmetry so the removal does something
    const auto f1 = forces(*e, x, 0.9), f3 = forces(*e, x, 0.9, 0.3);
    double largest = 0;
    for (double v : f1)
      largest = std::max(largest, std::abs(v));
    ASSERT_GT(largest, 0);
    for (std::size_t i = 0; i < f1.size(); ++i)
      EXPECT_NEAR(f3[i], 0.3 * f1[i], 1e-14 * largest) << model << " " << i;
  }
}

TEST(Contraction, BadInputNamesTheKey) {
  const Fixture fx;
  const auto& m = fx.model;
  const std::string tw = "model: time_window, pressure: 1000 Ba, ";
  expect_input_error(
      [&] { contraction(m, "{" + tw + "window: 2 s, length: 3 cm}"); },
      {"solid.effects.0.contraction.window", "window and length both set the window; give one"});
  expect_input_error([&] { contraction(m, "{" + tw + "window: 0.2 s, ramp: 0.15 s}"); },
                     {"solid.effects.0.contraction.window", "twice the ramp", "window >= 2 ramp"});
  expect_input_error([&] { contraction(m, "{" + tw + "length: 0.5 cm, ramp: 0.1 s}"); },
                     {"solid.effects.0.contraction.length", "twice the ramp"});
  expect_input_error([&] { contraction(m, "{model: constant_window, pressure: 1 Ba, ramp: 1 s}"); },
                     {"solid.effects.0.contraction.ramp"});
  expect_input_error([&] { contraction(m, "{pressure: 1000 Ba}"); },
                     {"solid.effects.0.contraction.model"});
  expect_input_error([&] { contraction(m, "{model: constant_window}"); },
                     {"solid.effects.0.contraction", "pressure or force_per_node"});
  expect_input_error(
      [&] { contraction(m, "{model: constant_window, pressure: 1 Ba, force_per_node: 1 dyn}"); },
      {"pressure and force_per_node both set the load; give one"});
  expect_input_error([&] { contraction(m, "{model: constant_window, pressure: -1 Ba}"); },
                     {"solid.effects.0.contraction.pressure", "> 0"});
  expect_input_error([&] { contraction(m, "{model: constant_window, pressure: 1 Ba, speed: 0}"); },
                     {"solid.effects.0.contraction.speed", "> 0"});
  expect_input_error(
      [&] { contraction(m, "{model: constant_window, pressure: 1 Ba, length: 0 cm}"); },
      {"solid.effects.0.contraction.length", "> 0"});
  expect_input_error(
      [&] { contraction(m, "{model: constant_window, pressure: 1 Ba, start: 3 cm, end: 1 cm}"); },
      {"solid.effects.0.contraction.end", "behind start"});
  expect_input_error(
      [&] {
        contraction(m, "{model: constant_window, pressure: 1 Ba, start: 1.1 cm, end: 1.2 cm}");
      },
      {"solid.effects.0.contraction", "enclose no cross-section ring"});
  expect_input_error([&] { contraction(m, "{model: constant_window, pressure: 1 Ba, name: A B}"); },
                     {"solid.effects.0.contraction.name"});

  TetMesh bare = generate_tube(tube_spec());
  bare.rings.clear();
  const SolidModel no_rings(bare, linear_wall(0.2));
  expect_input_error([&] { contraction(no_rings, "{model: constant_window, pressure: 1 Ba}"); },
                     {"solid.effects.0.contraction: the mesh has no cross-section rings; a "
                      "contraction needs a generated ureter or tube mesh"});
  TetMesh no_outer = generate_tube(tube_spec());
  no_outer.face_sets.erase("outer");
  const SolidModel without_outer(no_outer, linear_wall(0.2));
  expect_input_error(
      [&] { contraction(without_outer, "{model: constant_window, pressure: 1 Ba}"); },
      {"solid.effects.0.contraction.distribution", "no face set 'outer'"});
}

}  // namespace
}  // namespace urosim::solid
