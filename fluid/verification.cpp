#include "fluid/verification.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "common/error.hpp"
#include "fluid/fluid_setup.hpp"

namespace urosim::fluid {

namespace {

const std::vector<std::string> kNames{"taylor_green", "plane_poiseuille", "square_duct",
                                      "ghia_cavity"};

double max_all(double v, MPI_Comm comm) {
  double out = 0;
  MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_MAX, comm);
  return out;
}

bool whole_face(const BoundaryConditions& bc, int f, BcType type) {
  return !bc.grid().periodic[f / 2] && bc.has(f, type) &&
         !(bc.has(f, BcType::kNoSlip) + bc.has(f, BcType::kFreeSlip) +
               bc.has(f, BcType::kPressure) + bc.has(f, BcType::kVelocity) >
           1);
}

// The direction whose two faces are pressure faces: the flow's, and G = -dp/dx along it.
int pressure_direction(const BoundaryConditions& bc, const std::string& who, double& gradient) {
  for (int d = 0; d < 3; ++d)
    if (whole_face(bc, 2 * d, BcType::kPressure) && whole_face(bc, 2 * d + 1, BcType::kPressure)) {
      const Grid& g = bc.grid();
      gradient = (bc.at(2 * d, 0, 0).pressure - bc.at(2 * d + 1, 0, 0).pressure) /
                 (g.upper[d] - g.lower[d]);
      return d;
    }
  throw InputError(cat("diagnostics: ", who,
                       " needs pressure faces on both ends of one direction (fluid.boundaries)"));
}

std::vector<int> wall_directions(const BoundaryConditions& bc) {
  std::vector<int> walls;
  for (int d = 0; d < 3; ++d)
    if (whole_face(bc, 2 * d, BcType::kNoSlip) && whole_face(bc, 2 * d + 1, BcType::kNoSlip))
      walls.push_back(d);
  return walls;
}

void taylor_green(const NavierStokes& ns, const FluidSetup& s, Summary& summary) {
  UROSIM_CHECK(s.initial.kind == InitialCondition::Kind::kTaylorGreen,
               "diagnostics: taylor_green needs fluid.initial.taylor_green");
  const Grid& g = ns.grid();
  const double k = 2 * M_PI / (g.upper[0] - g.lower[0]), big_u = s.initial.amplitude;
  const double f = std::exp(-2 * ns.properties().nu() * k * k * ns.state().time);
  double err = 0, sum2 = 0;
  const auto& u = ns.state().u;
  for_each_value(u[0], [&](int i, int j, int, double v) {
    const double x = g.face(0, i) - g.lower[0], y = g.centre(1, j) - g.lower[1];
    const double e = v + big_u * std::cos(k * x) * std::sin(k * y) * f;
    err = std::max(err, std::abs(e));
    sum2 += e * e;
  });
  for_each_value(u[1], [&](int i, int j, int, double v) {
    const double x = g.centre(0, i) - g.lower[0], y = g.face(1, j) - g.lower[1];
    const double e = v - big_u * std::sin(k * x) * std::cos(k * y) * f;
    err = std::max(err, std::abs(e));
    sum2 += e * e;
  });
  double all2 = 0;
  MPI_Allreduce(&sum2, &all2, 1, MPI_DOUBLE, MPI_SUM, ns.decomposition().comm());
  summary.result("velocity_relative_error", max_all(err, ns.decomposition().comm()) / (big_u * f));
  // RMS over the 2 N faces of u and v, against the exact field's RMS U F / 2.
  summary.result("velocity_rms_relative_error",
                 std::sqrt(all2 / (2.0 * g.num_cells())) / (0.5 * big_u * f));
  summary.result("decay_factor", f);
}

void plane_poiseuille(const NavierStokes& ns, Summary& summary) {
  const BoundaryConditions& bc = ns.boundaries();
  double gradient = 0;
  const int d = pressure_direction(bc, "plane_poiseuille", gradient);
  const auto walls = wall_directions(bc);
  UROSIM_CHECK(walls.size() == 1, "diagnostics: plane_poiseuille needs no-slip walls on both ",
               "faces of exactly one direction, found ", walls.size());
  const int w = walls[0];
  const Grid& g = ns.grid();
  const double height = g.upper[w] - g.lower[w], mu = ns.properties().viscosity;
  const double centre = gradient * height * height / (8 * mu);
  double err = 0;
  for_each_value(ns.state().u[d], [&](int i, int j, int k, double v) {
    const std::array<int, 3> idx{i, j, k};
    const double y = g.centre(w, idx[w]) - g.lower[w];
    err = std::max(err, std::abs(v - gradient * y * (height - y) / (2 * mu)));
  });
  summary.result("velocity_relative_error", max_all(err, ns.decomposition().comm()) / centre);
  const double h = g.h(w);
  summary.result("predicted_relative_error", (h / height) * (h / height));
  summary.result("exact_centre_velocity", centre);
}

void square_duct(const NavierStokes& ns, Summary& summary) {
  const BoundaryConditions& bc = ns.boundaries();
  double gradient = 0;
  const int d = pressure_direction(bc, "square_duct", gradient);
  const auto walls = wall_directions(bc);
  UROSIM_CHECK(walls.size() == 2, "diagnostics: square_duct needs no-slip walls on both faces of ",
               "the two directions across the flow, found ", walls.size());
  const Grid& g = ns.grid();
  const double w0 = g.upper[walls[0]] - g.lower[walls[0]],
               w1 = g.upper[walls[1]] - g.lower[walls[1]];
  const double a = std::min(w0, w1) / 2, b = std::max(w0, w1) / 2, mu = ns.properties().viscosity;
  double series = 0;
  for (int i = 1; i < 200; i += 2)
    series += std::tanh(i * M_PI * b / (2 * a)) / std::pow(i, 5);
  const double exact =
      4 * b * a * a * a * gradient / (3 * mu) * (1 - 192 * a / (std::pow(M_PI, 5) * b) * series);
  const double q = flow_rate(ns, d, 0.5 * (g.lower[d] + g.upper[d]));
  summary.result("flow_rate", q);
  summary.result("exact_flow_rate", exact);
  summary.result("flow_rate_relative_error", std::abs(q - exact) / exact);
}

// The line average over the span (periodic) direction of f at index `at` of direction `fixed`,
// as a function of the index along `along`.
std::vector<double> profile(const PatchField& f, int along, int n_along, int fixed, int at,
                            int n_span, MPI_Comm comm) {
  std::vector<double> local(n_along, 0.0), out(n_along, 0.0);
  for_each_value(f, [&](int i, int j, int k, double v) {
    const std::array<int, 3> idx{i, j, k};
    if (idx[fixed] == at && idx[along] < n_along) local[idx[along]] += v / n_span;
  });
  MPI_Allreduce(local.data(), out.data(), n_along, MPI_DOUBLE, MPI_SUM, comm);
  return out;
}

// Linear interpolation of (s, v) pairs (s increasing) at x.
double interpolate(const std::vector<double>& s, const std::vector<double>& v, double x) {
  const auto it = std::upper_bound(s.begin(), s.end(), x);
  if (it == s.begin()) return v.front();
  if (it == s.end()) return v.back();
  const std::size_t i = static_cast<std::size_t>(it - s.begin());
  const double t = (x - s[i - 1]) / (s[i] - s[i - 1]);
  return v[i - 1] + t * (v[i] - v[i - 1]);
}

void ghia_cavity(const NavierStokes& ns, Summary& summary) {
  // Ghia, Ghia & Shin 1982, Re 100, Tables I and II (validation.md).
  static const std::vector<double> gy{0,      0.0547, 0.0625, 0.0703, 0.1016, 0.1719,
                                      0.2813, 0.4531, 0.5,    0.6172, 0.7344, 0.8516,
                                      0.9531, 0.9609, 0.9688, 0.9766, 1};
  static const std::vector<double> gu{0,        -0.03717, -0.04192, -0.04775, -0.06434, -0.10150,
                                      -0.15662, -0.21090, -0.20581, -0.13641, 0.00332,  0.23151,
                                      0.68717,  0.73722,  0.78871,  0.84123,  1};
  static const std::vector<double> gx{0,      0.0625, 0.0703, 0.0781, 0.0938, 0.1563,
                                      0.2266, 0.2344, 0.5,    0.8047, 0.8594, 0.9063,
                                      0.9453, 0.9531, 0.9609, 0.9688, 1};
  static const std::vector<double> gv{0,        0.09233,  0.10091,  0.10890,  0.12317,  0.16077,
                                      0.17507,  0.17527,  0.05454,  -0.24533, -0.22445, -0.16914,
                                      -0.10313, -0.08864, -0.07391, -0.05906, 0};
  const BoundaryConditions& bc = ns.boundaries();
  const Grid& g = ns.grid();
  int lid = -1;
  for (int f = 0; f < 6; ++f)
    if (!g.periodic[f / 2] && whole_face(bc, f, BcType::kNoSlip)) {
      const auto& v = bc.at(f, 0, 0).velocity;
      if (v[0] != 0 || v[1] != 0 || v[2] != 0) lid = f;
    }
  UROSIM_CHECK(lid >= 0 && lid % 2 == 1,
               "diagnostics: ghia_cavity needs a moving no-slip wall (the lid) on an upper face");
  const int n = lid / 2;
  const auto& vel = bc.at(lid, 0, 0).velocity;
  int t = -1;
  for (int d = 0; d < 3; ++d)
    if (vel[d] != 0) t = d;
  const int span = 3 - n - t;
  UROSIM_CHECK(g.periodic[span], "diagnostics: ghia_cavity is 2D: the direction across the lid's ",
               "motion and normal must be periodic");
  UROSIM_CHECK(g.cells[t] % 2 == 0 && g.cells[n] % 2 == 0,
               "diagnostics: ghia_cavity needs even cell counts in the cavity's plane (its centre "
               "lines lie on faces)");
  const double big_u = vel[t], length = g.upper[t] - g.lower[t];
  const MPI_Comm comm = ns.decomposition().comm();
  const auto& u = ns.state().u;
  // u_t on the vertical centre line (t-faces at the middle), against y from the fixed wall.
  const auto ut = profile(u[t], n, g.cells[n], t, g.cells[t] / 2, g.cells[span], comm);
  std::vector<double> s{0.0}, vals{0.0};
  for (int j = 0; j < g.cells[n]; ++j) {
    s.push_back((g.centre(n, j) - g.lower[n]) / (g.upper[n] - g.lower[n]));
    vals.push_back(ut[j] / big_u);
  }
  s.push_back(1.0);
  vals.push_back(1.0);
  double eu = 0;
  for (std::size_t i = 0; i < gy.size(); ++i)
    eu = std::max(eu, std::abs(interpolate(s, vals, gy[i]) - gu[i]));
  // u_n on the horizontal centre line (n-faces at the middle).
  const auto un = profile(u[n], t, g.cells[t], n, g.cells[n] / 2, g.cells[span], comm);
  s.assign({0.0});
  vals.assign({0.0});
  for (int i = 0; i < g.cells[t]; ++i) {
    s.push_back((g.centre(t, i) - g.lower[t]) / length);
    vals.push_back(un[i] / big_u);
  }
  s.push_back(1.0);
  vals.push_back(0.0);
  double ev = 0;
  for (std::size_t i = 0; i < gx.size(); ++i)
    ev = std::max(ev, std::abs(interpolate(s, vals, gx[i]) - gv[i]));
  summary.result("ghia_u_max_error", eu);
  summary.result("ghia_v_max_error", ev);
  summary.result("reynolds", std::abs(big_u) * length / ns.properties().nu());
}

}  // namespace

bool is_verification(const std::string& name) {
  return std::find(kNames.begin(), kNames.end(), name) != kNames.end();
}

std::string verification_names() {
  std::string out;
  for (const auto& n : kNames)
    out += (out.empty() ? "" : ", ") + n;
  return out;
}

void verify(const std::string& name, const NavierStokes& ns, const FluidSetup& setup,
            Summary& summary) {
  if (name == "taylor_green") taylor_green(ns, setup, summary);
  if (name == "plane_poiseuille") plane_poiseuille(ns, summary);
  if (name == "square_duct") square_duct(ns, summary);
  if (name == "ghia_cavity") ghia_cavity(ns, summary);
}

double flow_rate(const NavierStokes& ns, int d, double at) {
  return flow_rate_within(ns, d, at, {}, std::numeric_limits<double>::infinity());
}

double flow_rate_within(const NavierStokes& ns, int d, double at,
                        const std::array<double, 3>& centre, double radius) {
  const Grid& g = ns.grid();
  const auto t = tangential(d);
  const int face = std::clamp(static_cast<int>(std::lround((at - g.lower[d]) / g.h(d))), 0,
                              g.periodic[d] ? g.cells[d] - 1 : g.cells[d]);
  const double area = g.cell_volume() / g.h(d);
  double q = 0;
  for_each_value(ns.state().u[d], [&](int i, int j, int k, double v) {
    const std::array<int, 3> idx{i, j, k};
    if (idx[d] != face) return;
    const double a = g.centre(t[0], idx[t[0]]) - centre[t[0]];
    const double b = g.centre(t[1], idx[t[1]]) - centre[t[1]];
    if (!std::isfinite(radius) || a * a + b * b <= radius * radius) q += v * area;
  });
  double all = 0;
  MPI_Allreduce(&q, &all, 1, MPI_DOUBLE, MPI_SUM, ns.decomposition().comm());
  return all;
}

}  // namespace urosim::fluid
