// The adaptive step of a table wall (solid/time_step_control.hpp): the table's running maximum,
// and the element-by-element limit against its definition, evaluated independently.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "solid/mesh.hpp"
#include "solid/time_step_control.hpp"

namespace urosim::solid {
namespace {

// The O(log n) running maximum must equal the scan it replaced at every strain, on a table that
// is not monotone (a softening row must not lower the bound).
TEST(TimeStepControl, RunningMaximumEqualsScan) {
  const std::vector<double> eps{0.01, 0.05, 0.1, 0.2, 0.3};
  const std::vector<double> g{1000.0, 3000.0, 2000.0, 9000.0, 4000.0};
  const ShearModulusTable t(eps, g);
  for (double e = 0.0; e <= 0.4; e += 0.0037) {
    bool clamped = false;
    double scan = t(e, clamped);
    for (std::size_t k = 0; k < eps.size() && eps[k] <= e; ++k)
      scan = std::max(scan, g[k]);
    EXPECT_DOUBLE_EQ(t.max_modulus_up_to(e), scan) << "eps " << e;
  }
}

// An evenly spaced table (a generated one, as configs/materials/ureter_fung.csv) computes its row
// instead of searching it: the same G and the same running maximum as the search, at every strain,
// the rows themselves (where rounding could put the computed row one off) and outside the table.
TEST(TimeStepControl, EvenTableRowEqualsSearch) {
  std::vector<double> eps, g, eps_uneven;
  for (int k = 0; k <= 160; ++k) {
    eps.push_back(0.0025 * k);
    g.push_back(1000.0 + 7.0 * k + (k % 7 == 3 ? 500.0 : 0.0));  // not monotone
  }
  eps_uneven = eps;
  eps_uneven[80] += 1e-6;  // no longer even: searched
  const ShearModulusTable even(eps, g), uneven(eps_uneven, g);
  auto search = [&](double e) {  // linear interpolation by std::upper_bound, the reference
    if (!(e >= eps.front())) return g.front();
    if (e >= eps.back()) return g.back();
    const auto i = std::upper_bound(eps.begin(), eps.end(), e) - eps.begin();
    const double t = (e - eps[i - 1]) / (eps[i] - eps[i - 1]);
    return g[i - 1] + t * (g[i] - g[i - 1]);
  };
  std::vector<double> probes{-0.1, 0.41, 0.4, 1.0};
  for (double e : eps)
    probes.insert(probes.end(), {e, std::nextafter(e, -1.0), std::nextafter(e, 1.0)});
  for (double e = 0.0; e < 0.4; e += 0.000731)
    probes.push_back(e);
  for (double e : probes) {
    bool clamped = false;
    EXPECT_EQ(even(e, clamped), search(e)) << "eps " << e;
    double scan = search(e);
    for (std::size_t k = 0; k < eps.size() && eps[k] <= e; ++k)
      scan = std::max(scan, g[k]);
    EXPECT_EQ(even.max_modulus_up_to(e), scan) << "eps " << e;
    if (std::abs(e - 0.2) > 1e-5) {  // away from the moved row, the searched table agrees
      EXPECT_EQ(uneven.max_modulus_up_to(e), scan) << "eps " << e;
    }
  }
}

SolidModel fung_tube() {
  TubeSpec s;
  s.inner_radius = 0.1;
  s.outer_radius = 0.25;
  s.length = 1.0;
  s.around = 12;
  s.through = 3;
  s.along = 4;
  WallMaterial w;
  w.poisson = 0.35;
  w.density = 1.0;
  w.damping = 1.0;
  std::vector<double> eps, g;
  for (int k = 0; k <= 40; ++k) {  // the Fung law of configs/materials/ureter_fung.csv
    const double e = 0.01 * k + 0.0025;
    eps.push_back(e);
    g.push_back(183.776 * (std::exp(24.5122 * e) - 1.0) / (2.0 * 1.35 * e));
  }
  w.table = ShearModulusTable(eps, g);
  return SolidModel(generate_tube(s), w);
}

// Each element's limit with its own altitude and strain, the smallest of them, times the safety
// factor; the one strained element is not the thinnest, so the step beats the old bound (the
// stiffest G on the thinnest element) and still respects the strained element's own limit.
TEST(TimeStepControl, ElementByElementLimit) {
  const SolidModel model = fung_tube();
  const double safety = 0.9;
  const TimeStepControl control(model, 1.0, safety, 0.0, true);
  ASSERT_TRUE(control.adaptive());
  const auto h = model.altitudes();
  const int n = model.num_tets();
  const int thickest = static_cast<int>(std::max_element(h.begin(), h.end()) - h.begin());
  ElementStats stats;
  stats.eps_eq.assign(n, 0.01);
  stats.eps_eq[thickest] = 0.3;

  const auto& table = *model.material().table;
  double expected = 1e300;
  for (int e = 0; e < n; ++e) {
    const double g = table.max_modulus_up_to(1.2 * stats.eps_eq[e] + 0.02);
    const double nu = 0.35, lambda = 2 * g * nu / (1 - 2 * nu), m = lambda + 2 * g;
    const double omega = 2 * std::sqrt(m) / h[e];  // density 1
    const double xi = model.material().damping * omega / m;
    expected = std::min(expected, 2 / omega * (std::sqrt(1 + xi * xi) - xi));
  }
  expected *= safety;
  const double dt = control.next(stats, 1.0);  // no growth cap at a previous step of 1 s
  EXPECT_NEAR(dt, expected, 1e-12 * expected);
  const double old_bound =
      safety * model.stable_time_step(0.0, table.max_modulus_up_to(1.2 * 0.3 + 0.02));
  EXPECT_GT(dt, old_bound);
  EXPECT_LE(dt, safety * model.stable_time_step_of(h[thickest], 0.0,
                                                   table.max_modulus_up_to(1.2 * 0.3 + 0.02)));
  // Growth is capped at 1% a step; a shrink is taken at once.
  EXPECT_DOUBLE_EQ(control.next(stats, 0.5 * dt), 0.505 * dt);
}

// Selective mass scaling to three times the wall's limit: every element reaches the target (to
// the bisection's 1e-9), the elements already above it keep their density, the lumped masses add
// up to the wall's mass plus the added mass reported, and the model's own limit becomes the target.
// The density an independent evaluation of the limit needs (omega = 2 sqrt(M / rho) / h, xi =
// mu omega / M: the viscous limit grows as rho, the elastic one as sqrt(rho)) gives the target too.
TEST(MassScaling, EveryElementReachesTheTargetAndTheMassesAddUp) {
  SolidModel model = fung_tube();
  const double g = model.material().table->max_modulus_up_to(0.02), mu = 1.0, nu = 0.35;
  const double before = model.stable_time_step(0.0, g);
  double wall_mass = 0;
  for (double m : model.mass())
    wall_mass += m;
  const int n = model.num_tets();
  std::vector<double> unscaled(n);
  for (int e = 0; e < n; ++e)
    unscaled[e] = model.element_time_step(e, 0.0, g);
  const double target = 3.0 * before;
  const auto ms = model.scale_masses(target, 0.0, g);
  ASSERT_GT(ms.elements, 0);
  EXPECT_GT(ms.max_density_factor, 1.0);
  int scaled = 0;
  const auto h = model.altitudes();
  for (int e = 0; e < n; ++e) {
    const double dt = model.element_time_step(e, 0.0, g);
    if (unscaled[e] >= target) {
      EXPECT_DOUBLE_EQ(dt, unscaled[e]) << "element " << e;
      continue;
    }
    ++scaled;
    EXPECT_NEAR(dt, target, 1e-9 * target) << "element " << e;
    // The density that gives dt, by the formula (lambda + 2G = M).
    const double M = 2 * g * nu / (1 - 2 * nu) + 2 * g;
    double lo = 1, hi = 1e12;
    for (int k = 0; k < 200; ++k) {
      const double rho = std::sqrt(lo * hi), omega = 2 * std::sqrt(M / rho) / h[e];
      const double xi = mu * omega / M;
      (2 / omega * (std::sqrt(1 + xi * xi) - xi) < target ? lo : hi) = rho;
    }
    EXPECT_NEAR(model.stable_time_step_of(h[e], 0.0, g, hi), target, 1e-9 * target);
  }
  EXPECT_EQ(scaled, ms.elements);
  double total = 0;
  for (double m : model.mass())
    total += m;
  EXPECT_NEAR(total, wall_mass * (1 + ms.added_mass_fraction), 1e-12 * total);
  EXPECT_NEAR(model.stable_time_step(0.0, g), target, 1e-9 * target);
  // The step control's closed form follows the scaled densities; the reference masses stay.
  for (int e = 0; e < n; ++e) {
    const double dt = model.element_time_step(e, 0.0, g);
    EXPECT_NEAR(model.element_rate(e, g), 2.0 / dt, 1e-12 * 2.0 / dt) << "element " << e;
  }
  double reference = 0;
  for (double m : model.reference_mass())
    reference += m;
  EXPECT_NEAR(reference, wall_mass, 1e-12 * wall_mass);
}

}  // namespace
}  // namespace urosim::solid
