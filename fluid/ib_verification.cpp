#include "fluid/ib_verification.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/error.hpp"
#include "fluid/fluid_setup.hpp"
#include "fluid/verification.hpp"

namespace urosim::fluid {

namespace {

using Kind = geometry::WallShape::Kind;

const std::vector<std::string> kNames{"ib_pipe_poiseuille", "ib_square_duct", "peristaltic_pumping",
                                      "schafer_turek", "sphere_drag"};

const Wall& first_wall(const ImmersedWalls& walls, const std::string& who, Kind kind,
                       const char* what) {
  UROSIM_CHECK(!walls.walls().empty() && walls.walls()[0].shape().kind == kind,
               "diagnostics: ", who, " needs a ", what, " as the first wall under fluid.effects");
  return walls.walls()[0];
}

double axial_force(const Wall& w, const std::string& who) {
  const double g = w.lumen_force()[w.along()];
  UROSIM_CHECK(g != 0, "diagnostics: ", who, " needs a lumen_force along the wall's axis");
  return g;
}

void report_flow(const ImmersedWalls& walls, const NavierStokes& ns, const IbRunFigures& f,
                 double exact, double lumen_area, Summary& summary) {
  const Wall& w = walls.walls()[0];
  const Grid& g = ns.grid();
  const double q = walls.lumen_flow_rate(0, 0.5 * (g.lower[w.along()] + g.upper[w.along()]));
  summary.result("flow_rate", q);
  summary.result("flow_rate_exact", exact);
  summary.result("flow_rate_relative_error", std::abs(q - exact) / std::abs(exact));
  summary.result("wall_slip", f.slip / std::abs(q / lumen_area));
}

void pipe(const ImmersedWalls& walls, const NavierStokes& ns, const IbRunFigures& f,
          Summary& summary) {
  const Wall& w = first_wall(walls, "ib_pipe_poiseuille", Kind::kTube, "rigid tube");
  const double r = w.shape().radius, mu = ns.properties().viscosity;
  const double g = axial_force(w, "ib_pipe_poiseuille");
  report_flow(walls, ns, f, M_PI * g * std::pow(r, 4) / (8 * mu), M_PI * r * r, summary);
  // The wall's shear stress, G R / 2 all round.
  const double tau = walls.wall_shear_stress(0).mean;
  summary.result("wall_shear_stress_relative_error", std::abs(tau - g * r / 2) / (g * r / 2));
}

void duct(const ImmersedWalls& walls, const NavierStokes& ns, const IbRunFigures& f,
          Summary& summary) {
  const Wall& w = first_wall(walls, "ib_square_duct", Kind::kDuct, "rigid duct");
  const double a = w.shape().radius, mu = ns.properties().viscosity;
  double series = 0;  // White Eq 3-48 with a = b
  for (int i = 1; i < 200; i += 2)
    series += std::tanh(i * M_PI / 2) / std::pow(i, 5);
  const double g = axial_force(w, "ib_square_duct");
  const double q = 4 * std::pow(a, 4) * g / (3 * mu) * (1 - 192 / std::pow(M_PI, 5) * series);
  report_flow(walls, ns, f, q, 4 * a * a, summary);
  // The mean wall shear stress balances the lumen's force: G (2a)^2 / (8a) = G a / 2.
  const double tau = walls.wall_shear_stress(0).mean;
  summary.result("wall_shear_stress_relative_error", std::abs(tau - g * a / 2) / (g * a / 2));
}

void peristaltic(const ImmersedWalls& walls, const NavierStokes& ns, const FluidSetup& s,
                 const IbRunFigures& f, Summary& summary) {
  const std::string who = "peristaltic_pumping";
  UROSIM_CHECK(
      !walls.walls().empty() && walls.walls()[0].law() && walls.walls()[0].law()->period() > 0,
      "diagnostics: ", who, " needs a prescribed_wall with motion: peristaltic_wave first");
  const Wall& w = walls.walls()[0];
  const auto& law = dynamic_cast<const geometry::PeristalticWave&>(*w.law());
  UROSIM_CHECK(f.mean_window >= law.period() * (1 - 1e-9), "diagnostics: ", who,
               ": the run (time.end = ", s.end_time, " s) must span at least one period, ",
               law.period(), " s");
  const double a = law.mean_radius(), phi = law.amplitude_ratio(), lambda = law.wavelength(),
               c = law.speed(), mu = ns.properties().viscosity;
  const double dp = -w.lumen_force()[w.along()] * lambda;  // the rise per wavelength
  const double qbar = f.mean_lumen_flow / f.mean_window;
  const double phi2 = phi * phi, j2 = std::pow(1 - phi2, -1.5);
  double measured = 0, theory = 0;
  if (w.shape().kind == Kind::kTube) {
    const double j4 = (2 + 3 * phi2) / (2 * std::pow(1 - phi2, 3.5));
    measured = qbar / (M_PI * a * a * c);
    theory = 1 + phi2 / 2 - (j2 + dp * a * a / (8 * mu * lambda * c)) / j4;
  } else {
    const Grid& g = ns.grid();
    const int depth_axis = 3 - w.shape().axis - w.along();
    const double depth = g.upper[depth_axis] - g.lower[depth_axis];
    const double j3 = (2 + phi2) / (2 * std::pow(1 - phi2, 2.5));
    measured = qbar / depth / (2 * a * c);
    theory = 1 - (j2 + dp * a * a / (3 * mu * lambda * c)) / j3;
  }
  summary.result("mean_flow_normalised", measured);
  summary.result("mean_flow_theory", theory);
  summary.result("mean_flow_error", measured - theory);
  summary.result("mean_flow_relative_error", std::abs(measured - theory) / std::abs(theory));
  summary.result("reynolds_number", ns.properties().density * c * a / mu);
}

// The cell-centred pressure at the centre of the cell holding x (0 where no rank holds it).
double cell_pressure(const NavierStokes& ns, const std::array<double, 3>& x) {
  const Grid& g = ns.grid();
  std::array<int, 3> c{};
  for (int d = 0; d < 3; ++d)
    c[d] = std::clamp(static_cast<int>((x[d] - g.lower[d]) / g.h(d)), 0, g.cells[d] - 1);
  double v = 0, all = 0;
  const auto& patches = ns.decomposition().patches();
  for (std::size_t q = 0; q < patches.size(); ++q)
    if (patches[q].contains(c[0], c[1], c[2])) v = ns.state().p[q](c[0], c[1], c[2]);
  MPI_Allreduce(&v, &all, 1, MPI_DOUBLE, MPI_SUM, ns.decomposition().comm());
  return all;
}

void turek(const ImmersedWalls& walls, const NavierStokes& ns, Summary& summary) {
  const Wall& w = first_wall(walls, "schafer_turek", Kind::kCylinder, "rigid cylinder");
  const Grid& g = ns.grid();
  const int axis = w.shape().axis;
  UROSIM_CHECK(axis == 2 && g.periodic[2], "diagnostics: schafer_turek needs the cylinder along z",
               " and z periodic");
  const double depth = g.upper[2] - g.lower[2], d = 2 * w.shape().radius;
  const double rho = ns.properties().density;
  // The inflow's mean speed from the flow through the inlet face.
  const double area = (g.upper[1] - g.lower[1]) * depth;
  const double u_mean = flow_rate(ns, 0, g.lower[0]) / area;
  const auto force = walls.force_on(0);
  const double scale = 0.5 * rho * u_mean * u_mean * d * depth;
  summary.result("drag_coefficient", force[0] / scale);
  summary.result("drag_coefficient_relative_error", std::abs(force[0] / scale - 5.5795) / 5.5795);
  summary.result("lift_coefficient", force[1] / scale);
  summary.result("reynolds_number", rho * u_mean * d / ns.properties().viscosity);
  // Front and back: cell centres on the axis y = centre, from 2h outside the surface outward;
  // the two nearest such centres on each side, extrapolated linearly to the surface.
  const double h = g.h(0), cx = w.shape().centre[0], cy = w.shape().centre[1];
  const double r = w.shape().radius, z = 0.5 * (g.lower[2] + g.upper[2]);
  const auto side = [&](double sign) {
    // The first cell centre at distance >= 2h from the surface, then the next one out.
    const double from = cx + sign * (r + 2 * h);
    const int i0 = sign < 0 ? static_cast<int>(std::floor((from - g.lower[0]) / h - 0.5))
                            : static_cast<int>(std::ceil((from - g.lower[0]) / h - 0.5));
    const int i1 = i0 + (sign < 0 ? -1 : 1);
    const double x0 = g.centre(0, i0), x1 = g.centre(0, i1);
    const double p0 = cell_pressure(ns, {x0, cy, z}), p1 = cell_pressure(ns, {x1, cy, z});
    const double xs = cx + sign * r;
    return p0 + (p1 - p0) * (xs - x0) / (x1 - x0);
  };
  const double dp = side(-1) - side(1);
  summary.result("pressure_difference", dp);
  summary.result("pressure_difference_relative_error", std::abs(dp - 0.1175) / 0.1175);
}

// Clift, Grace & Weber's standard drag curve (validation.md), 0.01 < Re <= 260.
double standard_sphere_drag(double re) {
  const double w = std::log10(re);
  if (re < 20) return 24 / re * (1 + 0.1315 * std::pow(re, 0.82 - 0.05 * w));
  return 24 / re * (1 + 0.1935 * std::pow(re, 0.6305));
}

void sphere(const ImmersedWalls& walls, const NavierStokes& ns, Summary& summary) {
  const Wall& w = first_wall(walls, "sphere_drag", Kind::kSphere, "rigid sphere");
  const Grid& g = ns.grid();
  // The stream runs along x: its speed is the mean through the inlet face.
  const double area = (g.upper[1] - g.lower[1]) * (g.upper[2] - g.lower[2]);
  const double u = flow_rate(ns, 0, g.lower[0]) / area, d = 2 * w.shape().radius;
  const double rho = ns.properties().density, re = rho * u * d / ns.properties().viscosity;
  UROSIM_CHECK(re > 0.01 && re <= 260, "diagnostics: sphere_drag: Re = ", re,
               " lies outside the standard drag curve's 0.01 < Re <= 260 (validation.md)");
  const double cd = walls.force_on(0)[0] / (0.5 * rho * u * u * M_PI * d * d / 4);
  const double standard = standard_sphere_drag(re);
  summary.result("drag_coefficient", cd);
  summary.result("drag_coefficient_standard", standard);
  summary.result("drag_coefficient_relative_error", std::abs(cd - standard) / standard);
  summary.result("reynolds_number", re);
  // d over the box's narrowest side: the walls raise the drag (Haberman & Sayre: x1.35 at 1/8
  // in Stokes flow), which the bench's box-size study measures.
  summary.result("blockage_ratio", d / std::min(g.upper[1] - g.lower[1], g.upper[2] - g.lower[2]));
}

}  // namespace

void IbStatistics::add(const IbStepResult& r) {
  ++steps_;
  iterations_ += r.iterations;
  iterations_max_ = std::max(iterations_max_, r.iterations);
  capped_ += r.converged || r.stalled ? 0 : 1;
  stalled_ += r.stalled ? 1 : 0;
  pressure_iterations_ += r.pressure_iterations;
  slip_max_ = std::max(slip_max_, r.slip);
}

void IbStatistics::report(const ImmersedWalls& walls, const FluidSetup& s, Summary& summary) const {
  summary.set("resolution", "ib_points", walls.points());
  const std::string section = "immersed_boundary";
  summary.set(section, "method",
              std::string(s.ib->method == IbMethod::kConjugateGradient ? "conjugate_gradient"
                                                                       : "multi_direct"));
  summary.set(section, "kernel", delta_kernel_names()[static_cast<int>(s.ib->kernel)]);
  summary.set(section, "distribution", std::string(s.ib->half_distribution ? "half" : "full"));
  summary.set(section, "retraction", s.retraction);
  summary.set(section, "inner_solve", std::string(s.ib->single_pass ? "single_pass" : "converged"));
  summary.set(section, "tolerance", s.ib->tolerance);
  summary.set(section, "iterations_mean", steps_ > 0 ? double(iterations_) / steps_ : 0.0);
  summary.set(section, "iterations_max", static_cast<long>(iterations_max_));
  // Steps whose loop stopped at max_iterations with the slip above the tolerance.
  summary.set(section, "steps_at_cap", capped_);
  // Conjugate gradient: steps that ended at the slip floor, above the tolerance.
  summary.set(section, "steps_stalled", stalled_);
  summary.set(section, "slip_max", slip_max_);
  summary.set(section, "pressure_iterations_per_step",
              steps_ > 0 ? double(pressure_iterations_) / steps_ : 0.0);
  for (std::size_t w = 0; w < walls.walls().size(); ++w) {
    const auto f = walls.force_on(static_cast<int>(w));
    const std::string name = walls.walls().size() == 1 ? "wall_force" : cat("wall_force_", w);
    summary.result(name + "_x", f[0]);
    summary.result(name + "_y", f[1]);
    summary.result(name + "_z", f[2]);
    const auto tau = walls.wall_shear_stress(static_cast<int>(w));
    const std::string suffix = walls.walls().size() == 1 ? "" : cat("_", w);
    summary.result("max_wall_shear_stress" + suffix, tau.max);
    summary.result("mean_wall_shear_stress" + suffix, tau.mean);
  }
}

bool is_ib_verification(const std::string& name) {
  return std::find(kNames.begin(), kNames.end(), name) != kNames.end();
}

std::string ib_verification_names() {
  std::string s;
  for (const auto& n : kNames)
    s += (s.empty() ? "" : ", ") + n;
  return s;
}

void verify_ib(const std::string& name, const ImmersedWalls& walls, const NavierStokes& ns,
               const FluidSetup& setup, const IbRunFigures& figures, Summary& summary) {
  if (name == "ib_pipe_poiseuille") pipe(walls, ns, figures, summary);
  if (name == "ib_square_duct") duct(walls, ns, figures, summary);
  if (name == "peristaltic_pumping") peristaltic(walls, ns, setup, figures, summary);
  if (name == "schafer_turek") turek(walls, ns, summary);
  if (name == "sphere_drag") sphere(walls, ns, summary);
}

}  // namespace urosim::fluid
