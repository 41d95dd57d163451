#include "solid/wall_diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace urosim::solid {

RadialDisplacement outer_radial_displacement_mid(const TetMesh& mesh, std::span<const double> x) {
  RadialDisplacement r;
  const auto it = mesh.node_sets.find("outer");
  if (it == mesh.node_sets.end()) return r;
  double lo[3], hi[3];
  for (int c = 0; c < 3; ++c) {
    lo[c] = std::numeric_limits<double>::max();
    hi[c] = -lo[c];
  }
  for (int i = 0; i < mesh.num_nodes(); ++i)
    for (int c = 0; c < 3; ++c) {
      lo[c] = std::min(lo[c], mesh.x[3 * i + c]);
      hi[c] = std::max(hi[c], mesh.x[3 * i + c]);
    }
  const double cx = 0.5 * (lo[0] + hi[0]), cy = 0.5 * (lo[1] + hi[1]);
  const double zmid = 0.5 * (lo[2] + hi[2]);
  // The middle 10% of the length; on a mesh too coarse to have a node layer there, the layer
  // nearest to mid-length.
  double nearest = std::numeric_limits<double>::max();
  for (int n : it->second)
    nearest = std::min(nearest, std::abs(mesh.x[3 * n + 2] - zmid));
  const double half_band = std::max(0.05 * (hi[2] - lo[2]), nearest);
  r.min = std::numeric_limits<double>::max();
  r.max = -r.min;
  double sum = 0;
  for (int n : it->second) {
    const double* X = &mesh.x[3 * n];
    if (std::abs(X[2] - zmid) > half_band * (1 + 1e-12)) continue;
    const double* p = &x[3 * n];
    const double u = std::hypot(p[0] - cx, p[1] - cy) - std::hypot(X[0] - cx, X[1] - cy);
    sum += u;
    r.min = std::min(r.min, u);
    r.max = std::max(r.max, u);
    ++r.nodes;
  }
  if (r.nodes == 0) return RadialDisplacement{};
  r.mean = sum / r.nodes;
  return r;
}

WallFields wall_fields(const SolidSolver& solver) {
  const SolidModel& model = solver.model();
  const SolidState& s = solver.state();
  WallFields f;
  f.displacement.resize(s.x.size());
  for (std::size_t i = 0; i < s.x.size(); ++i)
    f.displacement[i] = s.x[i] - model.mesh().x[i];
  auto e = model.element_fields(s.x, s.v);
  f.von_mises = std::move(e.von_mises);
  f.equivalent_strain = std::move(e.eps_eq);
  f.shear_modulus = std::move(e.shear_modulus);
  return f;
}

EnergyBalance energy_balance(const SolidSolver& solver) {
  const SolidState& s = solver.state();
  EnergyBalance e;
  e.injected = s.injected_kinetic_energy;
  // Before the first step the kinetic energy is what was set.
  e.kinetic = s.step > 0 ? solver.balance().kinetic_energy : e.injected;
  e.internal_work = s.internal_work;
  e.external_work = s.external_work;
  e.damping_work = s.damping_work;
  e.imbalance = e.kinetic - e.injected - e.internal_work - e.external_work + e.damping_work;
  const double scale = std::max(
      {std::abs(e.external_work), std::abs(e.internal_work), std::abs(e.injected), 1e-300});
  e.imbalance_relative = std::abs(e.imbalance) / scale;
  return e;
}

void report_energy(const EnergyBalance& energy, Summary& summary) {
  summary.set("energy", "kinetic", energy.kinetic);
  if (energy.injected != 0) summary.set("energy", "injected", energy.injected);
  summary.set("energy", "internal_work", energy.internal_work);
  summary.set("energy", "external_work", energy.external_work);
  summary.set("energy", "damping_work", energy.damping_work);
  summary.set("energy", "imbalance_relative", energy.imbalance_relative);
  summary.set("definitions", "energy",
              "work done on the nodes by each force, with the midpoint velocity of each step; "
              "kinetic = injected + internal_work + external_work - damping_work up to "
              "imbalance_relative x max(|external_work|, |internal_work|, injected); "
              "internal_work includes the wall's material damping, damping_work is the "
              "mass-proportional damping's");
  summary.result("energy_imbalance_relative", energy.imbalance_relative);
}

std::map<std::string, double> wall_results(const SolidSolver& solver) {
  std::map<std::string, double> r;
  const auto rd = outer_radial_displacement_mid(solver.model().mesh(), solver.state().x);
  if (rd.nodes > 0) {
    r["outer_radial_displacement_mid"] = rd.mean;
    r["outer_radial_displacement_mid_min"] = rd.min;
    r["outer_radial_displacement_mid_max"] = rd.max;
  }
  const WallFields f = wall_fields(solver);
  r["max_von_mises"] = *std::max_element(f.von_mises.begin(), f.von_mises.end());
  r["max_equivalent_strain"] =
      *std::max_element(f.equivalent_strain.begin(), f.equivalent_strain.end());
  r["kinetic_energy_final"] = solver.balance().kinetic_energy;
  return r;
}

}  // namespace urosim::solid
