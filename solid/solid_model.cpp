#include "solid/solid_model.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "solid/materials/equivalent_strain_potential.hpp"

namespace urosim::solid {

namespace {
std::array<const double*, 4> corners(std::span<const double> x, const std::array<int, 4>& t) {
  return {&x[3 * t[0]], &x[3 * t[1]], &x[3 * t[2]], &x[3 * t[3]]};
}

double tet_min_altitude(const std::array<const double*, 4>& p, double volume) {
  double best = std::numeric_limits<double>::max();
  for (int a = 0; a < 4; ++a) {
    const Vec3 q0(p[(a + 1) % 4]), q1(p[(a + 2) % 4]), q2(p[(a + 3) % 4]);
    const double area = 0.5 * (q1 - q0).cross(q2 - q0).norm();
    best = std::min(best, 3.0 * std::abs(volume) / area);
  }
  return best;
}
}  // namespace

SolidModel::SolidModel(TetMesh mesh, WallMaterial material)
    : mesh_(std::move(mesh)), material_(std::move(material)) {
  const int ne = num_tets(), nn = num_nodes();
  ref_.resize(ne);
  mass_.assign(nn, 0.0);
  altitude_.resize(ne);
  min_altitude_ = std::numeric_limits<double>::max();
  std::vector<int> count(nn + 1, 0);
  for (int e = 0; e < ne; ++e) {
    const auto& t = mesh_.tets[e];
    const auto p = corners(mesh_.x, t);
    ref_[e] = make_reference(p);
    altitude_[e] = tet_min_altitude(p, ref_[e].volume);
    min_altitude_ = std::min(min_altitude_, altitude_[e]);
    for (int a = 0; a < 4; ++a) {
      mass_[t[a]] += 0.25 * material_.density * ref_[e].volume;
      ++count[t[a] + 1];
    }
  }
  update_wave_factors();
  for (int i = 0; i < nn; ++i)
    count[i + 1] += count[i];
  node_slot_start_ = count;
  node_slots_.resize(4 * static_cast<std::size_t>(ne));
  std::vector<int> fill(count.begin(), count.end() - 1);
  for (int e = 0; e < ne; ++e)  // ascending e: the summation order is fixed by the mesh alone
    for (int a = 0; a < 4; ++a)
      node_slots_[fill[mesh_.tets[e][a]]++] = 4 * e + a;
  element_force_.assign(12 * static_cast<std::size_t>(ne), 0.0);
}

template <bool kTable, bool kDamped, SolidModel::Law kLaw>
void SolidModel::element_loop(std::span<const double> x, std::span<const double> v,
                              ElementStats& stats) const {
  const int ne = num_tets();
  const double nu = material_.poisson, mu = kDamped ? material_.damping : 0.0;
  const double g_const = material_.shear_modulus;
  const ShearModulusTable* table = kTable ? &*material_.table : nullptr;
  long clamped = 0;
  double min_j = 1;
  int min_j_element = -1;
#pragma omp parallel for schedule(static) reduction(+ : clamped)
  for (int e = 0; e < ne; ++e) {
    const auto& t = mesh_.tets[e];
    double g_used = g_const, eps = 0;
    bool out_of_table = false;
    double* fe = &element_force_[12 * static_cast<std::size_t>(e)];
    double J;
    if constexpr (kLaw == Law::kPotential) {
      J = tet_forces_potential<kDamped>(
          corners(x, t), corners(v, t), ref_[e], nu, mu,
          [&](double s) { return (*table)(s, out_of_table); }, fe, eps, g_used);
    } else {
      J = tet_forces<kDamped, kTable, kLaw == Law::kEq245VolumetricBulk>(
          corners(x, t), corners(v, t), ref_[e], nu, mu,
          [&](double eps_eq) {
            if constexpr (kTable) g_used = (*table)(eps_eq, out_of_table);
            return g_used;
          },
          fe, eps);
    }
    clamped += out_of_table ? 1 : 0;
    if constexpr (kTable) {
      stats.eps_eq[e] = eps;
      stats.shear_modulus[e] = g_used;
    }
    if (J <= 0.0) {
#pragma omp critical(urosim_min_j)
      if (J < min_j || (J == min_j && e < min_j_element)) {
        min_j = J;
        min_j_element = e;
      }
    }
  }
  stats.clamped = clamped;
  stats.min_J = min_j;
  stats.min_J_element = min_j_element;
}

void SolidModel::internal_forces(std::span<const double> x, std::span<const double> v,
                                 std::span<double> f, ElementStats& stats) const {
  const int ne = num_tets(), nn = num_nodes();
  const bool table = material_.table.has_value(), damped = material_.damping != 0.0;
  // Per-element strain and modulus are kept only where a table makes them vary; a linear wall
  // fills them at output time (element_stress and wall_fields).
  if (table) {
    stats.eps_eq.resize(ne);
    stats.shear_modulus.resize(ne);
  }
  if (material_.potential && damped)
    element_loop<true, true, Law::kPotential>(x, v, stats);
  else if (material_.potential)
    element_loop<true, false, Law::kPotential>(x, v, stats);
  else if (table && material_.volumetric_bulk && damped)
    element_loop<true, true, Law::kEq245VolumetricBulk>(x, v, stats);
  else if (table && material_.volumetric_bulk)
    element_loop<true, false, Law::kEq245VolumetricBulk>(x, v, stats);
  else if (table && damped)
    element_loop<true, true>(x, v, stats);
  else if (table)
    element_loop<true, false>(x, v, stats);
  else if (damped)
    element_loop<false, true>(x, v, stats);
  else
    element_loop<false, false>(x, v, stats);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < nn; ++i) {
    double s[3] = {0, 0, 0};
    for (int k = node_slot_start_[i]; k < node_slot_start_[i + 1]; ++k) {
      const double* fe = &element_force_[3 * static_cast<std::size_t>(node_slots_[k])];
      s[0] += fe[0];
      s[1] += fe[1];
      s[2] += fe[2];
    }
    f[3 * i] = s[0];
    f[3 * i + 1] = s[1];
    f[3 * i + 2] = s[2];
  }
}

SolidModel::ElementFields SolidModel::element_fields(std::span<const double> x,
                                                     std::span<const double> v) const {
  const int ne = num_tets();
  ElementFields out{std::vector<double>(ne), std::vector<double>(ne), std::vector<double>(ne)};
  const double nu = material_.poisson, mu = material_.damping;
#pragma omp parallel for schedule(static)
  for (int e = 0; e < ne; ++e) {
    double g = material_.shear_modulus;
    if (material_.potential) {
      const auto xe = corners(x, mesh_.tets[e]), ve = corners(v, mesh_.tets[e]);
      const Mat3 F = edge_matrix(xe) * ref_[e].dm_inv;
      const Mat3 L = edge_matrix(ve) * ref_[e].dm_inv * F.inverse();
      bool clamped = false;
      double eps = 0;
      const Mat3 s = potential_cauchy(
          F, 0.5 * (L + L.transpose()), nu, mu,
          [&](double q) { return (*material_.table)(q, clamped); }, eps, g);
      out.von_mises[e] = von_mises(s);
      out.eps_eq[e] = eps;
      out.shear_modulus[e] = g;
      continue;
    }
    const auto r = tet_response(
        corners(x, mesh_.tets[e]), corners(v, mesh_.tets[e]), ref_[e], nu, mu,
        [&](double eps) {
          bool clamped = false;
          if (material_.table) g = (*material_.table)(eps, clamped);
          return g;
        },
        material_.volumetric_bulk);
    out.von_mises[e] = von_mises(r.cauchy);
    out.eps_eq[e] = r.eps_eq;
    out.shear_modulus[e] = g;
  }
  return out;
}

double SolidModel::stable_time_step(double mass_damping, double shear_modulus) const {
  if (density_factor_.empty())
    return stable_time_step_of(min_altitude_, mass_damping, shear_modulus);
  double best = std::numeric_limits<double>::infinity();
  for (int e = 0; e < num_tets(); ++e)
    best = std::min(best, element_time_step(e, mass_damping, shear_modulus));
  return best;
}

void SolidModel::update_wave_factors() {
  const double nu = material_.poisson;
  p_wave_per_g_ = 2.0 * nu / (1.0 - 2.0 * nu) + 2.0;
  wave_factor_.resize(num_tets());
  for (int e = 0; e < num_tets(); ++e)
    wave_factor_[e] = 4.0 / (mass_density(e) * altitude_[e] * altitude_[e]);
}

SolidModel::MassScaling SolidModel::scale_masses(double dt, double mass_damping, double G) {
  const int ne = num_tets();
  MassScaling r;
  density_factor_.assign(ne, 1.0);
  double mass = 0, added = 0;
  for (int e = 0; e < ne; ++e) {
    const double m = material_.density * ref_[e].volume;
    mass += m;
    if (stable_time_step_of(altitude_[e], mass_damping, G) >= dt) continue;
    // The limit grows monotonically with the density (the viscous limit as rho, the elastic one
    // as sqrt(rho)): bisect on log rho for the density whose limit is dt.
    double lo = 0.0, hi = std::log(1e12);
    for (int k = 0; k < 80; ++k) {
      const double mid = 0.5 * (lo + hi);
      const double rho = material_.density * std::exp(mid);
      (stable_time_step_of(altitude_[e], mass_damping, G, rho) < dt ? lo : hi) = mid;
    }
    density_factor_[e] = std::exp(hi);
    added += m * (density_factor_[e] - 1.0);
    r.max_density_factor = std::max(r.max_density_factor, density_factor_[e]);
    ++r.elements;
  }
  if (reference_mass_.empty()) reference_mass_ = mass_;
  std::fill(mass_.begin(), mass_.end(), 0.0);
  for (int e = 0; e < ne; ++e)
    for (int a = 0; a < 4; ++a)
      mass_[mesh_.tets[e][a]] += 0.25 * material_.density * density_factor_[e] * ref_[e].volume;
  r.added_mass_fraction = added / mass;
  update_wave_factors();
  return r;
}

double SolidModel::stable_time_step_of(double h, double mass_damping, double G, double rho) const {
  const double nu = material_.poisson;
  const double lambda = 2.0 * G * nu / (1.0 - 2.0 * nu);
  const double modulus = lambda + 2.0 * G;  // P-wave modulus
  const double cp = std::sqrt(modulus / (rho > 0 ? rho : material_.density));
  const double omega_max = 2.0 * cp / h;
  // Eq 2.45's 2 mu D gives the P wave a viscosity 2 mu, i.e. a damping ratio mu omega / modulus.
  const double xi = material_.damping * omega_max / modulus + 0.5 * mass_damping / omega_max;
  return 2.0 / omega_max * (std::sqrt(1.0 + xi * xi) - xi);
}

}  // namespace urosim::solid
