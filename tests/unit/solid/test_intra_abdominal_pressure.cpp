// The intra-abdominal pressure effect (thesis 5.4, Eqs 5.29-5.41 with errata.md "Chapter 5") on
// the generated tube: the spring law's -K d on a translated ring, zero at the reference state, the
// constant law's magnitude and its continuity at zero drift, the load factor, and the errors.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "common/error.hpp"
#include "solid/effects/registry.hpp"
#include "unit/solid/linear_wall.hpp"

namespace urosim::solid {
namespace {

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

std::unique_ptr<SolidEffect> iap(const SolidModel& model, const std::string& yaml) {
  const Node node(YAML::Load(yaml), "solid.effects.1.intra_abdominal_pressure");
  return make_solid_effect("intra_abdominal_pressure", node, model);
}

std::vector<double> forces(SolidEffect& e, const std::vector<double>& x, double load_factor = 1) {
  SolidState s;
  s.x = x;
  std::vector<double> f(x.size(), 0.0);
  e.add_forces(s, 0.0, load_factor, f);
  return f;
}

Vec3 at(const std::vector<double>& f, int n) {
  return {f[3 * n], f[3 * n + 1], f[3 * n + 2]};
}

// The reference positions with ring k's nodes moved by d.
std::vector<double> moved(const TetMesh& mesh, int k, const Vec3& d) {
  std::vector<double> x = mesh.x;
  for (int n : mesh.rings[k].nodes)
    for (int i = 0; i < 3; ++i)
      x[3 * n + i] += d[i];
  return x;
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

struct Fixture {
  SolidModel model{generate_tube(tube_spec()), linear_wall(0.2)};
  const TetMesh& mesh() const { return model.mesh(); }
};

TEST(IntraAbdominalPressure, SpringPullsATranslatedRingBackWithMinusKd) {
  const Fixture fx;
  auto e = iap(fx.model, "{}");  // 4000 Ba x 0.025 cm2 -> K = 100 dyn/cm per node (Eq 5.41)
  const double K = 100.0;
  const Vec3 d(0.01, -0.02, 0.005);  // with an axial part: the full 3D drift is restored
  const int k = 5;
  const auto f = forces(*e, moved(fx.mesh(), k, d));
  std::vector<char> in_ring(fx.mesh().num_nodes(), 0);
  for (int n : fx.mesh().rings[k].nodes) {
    in_ring[n] = 1;
    EXPECT_LE((at(f, n) + K * d).norm(), 1e-12 * K * d.norm()) << n;
  }
  for (int n = 0; n < fx.mesh().num_nodes(); ++n)
    if (!in_ring[n]) {
      EXPECT_LE(at(f, n).norm(), 1e-12 * K * d.norm()) << n;
    }

  std::map<std::string, double> r;
  e->results(r);
  EXPECT_DOUBLE_EQ(r.at("iap_stiffness_dyn_per_cm_per_node"), K);
  EXPECT_NEAR(r.at("iap_max_drift"), d.norm(), 1e-12);
  EXPECT_EQ(e->label(), "intra_abdominal_pressure");
}

TEST(IntraAbdominalPressure, NoForceAtTheReferenceState) {
  const Fixture fx;
  for (const char* yaml : {"{}", "{law: constant}"}) {
    auto e = iap(fx.model, yaml);
    for (double v : forces(*e, fx.mesh().x))
      EXPECT_EQ(v, 0.0) << yaml;
  }
}

TEST(IntraAbdominalPressure, ConstantLawHasMagnitudeFAndIsContinuousAtZeroDrift) {
  const Fixture fx;
  auto e = iap(fx.model, "{law: constant, smoothing: 0.01 cm}");  // F = 100 dyn
  const double F = 100.0, eps = 0.01;
  const int k = 7, n = fx.mesh().rings[k].nodes[3];
  // Drift 0.5 cm >> smoothing: F |d| / sqrt(|d|^2 + eps^2), within 2e-4 of F, toward C0.
  const Vec3 d(0.3, 0.4, 0.0);
  const Vec3 fn = at(forces(*e, moved(fx.mesh(), k, d)), n);
  EXPECT_NEAR(fn.norm(), F * 0.5 / std::sqrt(0.25 + eps * eps), 1e-12 * F);
  EXPECT_NEAR(fn.norm(), F, 2.1e-4 * F);
  EXPECT_LE((fn.normalized() + d.normalized()).norm(), 1e-12);
  // Small drifts: the force goes to zero with the drift (linear, slope F / eps).
  for (double s : {1e-4, 1e-6, 1e-8}) {
    const Vec3 small = s * d.normalized();
    const Vec3 fs = at(forces(*e, moved(fx.mesh(), k, small)), n);
    EXPECT_NEAR(fs.norm(), F * s / std::sqrt(s * s + eps * eps), 1e-6 * F * s / eps) << s;
    EXPECT_LE(fs.norm(), F * s / eps * (1 + 1e-6)) << s;
  }
  std::map<std::string, double> r;
  e->results(r);
  EXPECT_DOUBLE_EQ(r.at("iap_force_per_node_dyn"), F);
}

TEST(IntraAbdominalPressure, ForceKeyAndLoadFactor) {
  const Fixture fx;
  auto e = iap(fx.model, "{force: 50 dyn}");
  const Vec3 d(0.0, 0.03, 0.0);
  const auto x = moved(fx.mesh(), 2, d);
  const auto f1 = forces(*e, x), f3 = forces(*e, x, 0.3);
  const int n = fx.mesh().rings[2].nodes[0];
  EXPECT_LE((at(f1, n) + 50.0 * d).norm(), 1e-12 * 50.0 * d.norm());
  for (std::size_t i = 0; i < f1.size(); ++i)
    EXPECT_NEAR(f3[i], 0.3 * f1[i], 1e-14 * 50.0 * d.norm());
  auto p = iap(fx.model, "{pressure: 2000 Ba, area_per_node: 0.01 cm2}");  // K = 20 dyn/cm
  EXPECT_LE((at(forces(*p, x), n) + 20.0 * d).norm(), 1e-12 * 20.0 * d.norm());
}

TEST(IntraAbdominalPressure, BadInputNamesTheKey) {
  const Fixture fx;
  const auto& m = fx.model;
  const std::string path = "solid.effects.1.intra_abdominal_pressure";
  expect_input_error([&] { iap(m, "{pressure: 4000 Ba, force: 100 dyn}"); },
                     {path, "pressure and force both set the load; give one"});
  expect_input_error([&] { iap(m, "{force: 100 dyn, area_per_node: 0.025 cm2}"); },
                     {path + ".area_per_node", "only applies with pressure"});
  expect_input_error([&] { iap(m, "{smoothing: 0.01 cm}"); },
                     {path + ".smoothing", "law: constant"});
  expect_input_error([&] { iap(m, "{law: constant, smoothing: 0 cm}"); },
                     {path + ".smoothing", "> 0"});
  expect_input_error([&] { iap(m, "{pressure: -1 Ba}"); }, {path + ".pressure", "> 0"});
  expect_input_error([&] { iap(m, "{law: linear}"); }, {path + ".law", "spring"});
  expect_input_error([&] { iap(m, "{presure: 1 Ba}"); }, {path + ".presure", "pressure"});
  TetMesh bare = generate_tube(tube_spec());
  bare.rings.clear();
  const SolidModel no_rings(bare, linear_wall(0.2));
  expect_input_error([&] { iap(no_rings, "{}"); },
                     {path + ": the mesh has no cross-section rings; intra-abdominal pressure "
                             "needs a generated ureter or tube mesh"});
}

}  // namespace
}  // namespace urosim::solid
