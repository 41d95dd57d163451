// The ureter diagnostics: ring geometry per sample, probe contact pressure, the observation node,
// and the files and results after the run (thesis 5.5). Plotting lives in ureter_plot.cpp.
#include "solid/ureter_diagnostics.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>

#include "common/error.hpp"
#include "common/log.hpp"
#include "common/signal.hpp"
#include "common/units.hpp"

namespace urosim::solid {
namespace {

using P3 = std::array<double, 3>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

double dot(const P3& a, const P3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
P3 cross(const P3& a, const P3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
P3 normalized(const P3& a) {
  const double n = std::sqrt(dot(a, a));
  return {a[0] / n, a[1] / n, a[2] / n};
}
P3 node(std::span<const double> x, int n) {
  return {x[3 * n], x[3 * n + 1], x[3 * n + 2]};
}
double distance(const P3& a, const P3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

/// An orthonormal pair spanning the plane normal to `tangent` (z when the ring has none).
std::pair<P3, P3> plane_basis(const P3& tangent) {
  const P3 t = dot(tangent, tangent) > 1e-24 ? normalized(tangent) : P3{0, 0, 1};
  // The axis least aligned with t keeps the cross product well conditioned.
  const int k = std::abs(t[0]) <= std::abs(t[1]) && std::abs(t[0]) <= std::abs(t[2])
                    ? 0
                    : (std::abs(t[1]) <= std::abs(t[2]) ? 1 : 2);
  P3 axis{0, 0, 0};
  axis[k] = 1;
  const P3 e1 = normalized(cross(t, axis));
  return {e1, cross(t, e1)};
}

double ba_per_mmhg() {
  static const double v = parse_quantity("1 mmHg", Dim::pressure, "mmHg");
  return v;
}

void check_probe_name(const Node& p, const std::string& name, std::set<std::string>& seen) {
  UROSIM_CHECK(!name.empty() && std::all_of(name.begin(), name.end(),
                                            [](unsigned char c) {
                                              return std::isalnum(c) || c == '_' || c == '-';
                                            }),
               p.path_of("name"), ": '", name,
               "'; accepted: letters, digits, '_' and '-' (it names CSV columns)");
  UROSIM_CHECK(seen.insert(name).second, p.path_of("name"), ": '", name,
               "' is the name of an earlier probe; accepted: a name of its own");
}

}  // namespace

UreterOutputOptions read_ureter_output(const Node& root) {
  UreterOutputOptions o;
  const auto out = root.optional_child("output");
  if (!out) return o;
  std::set<std::string> names;
  for (const Node& p : out->list("probes")) {
    ProbeSpec s;
    s.name = p.text("name");
    check_probe_name(p, s.name, names);
    const bool at = p.has("at"), arc = p.has("arc_length");
    UROSIM_CHECK(at != arc, p.path(),
                 ": give the probe's place as either 'at: [x, y, z]' (cm) or 'arc_length' (cm "
                 "along the centre line), ",
                 at ? "not both" : "got neither");
    if (arc) {
      s.arc_length = p.quantity("arc_length", Dim::length);
    } else {
      const auto v = p.quantities("at", Dim::length, 3);
      s.at = P3{v[0], v[1], v[2]};
    }
    p.done();
    o.probes.push_back(std::move(s));
  }
  if (out->has("observe_node")) {
    if (out->raw()["observe_node"].IsSequence()) {
      const auto v = out->quantities("observe_node", Dim::length, 3);
      o.observe_point = P3{v[0], v[1], v[2]};
    } else {
      o.observe_index = out->integer("observe_node");
      UROSIM_CHECK(*o.observe_index >= 0, out->path_of("observe_node"), ": ", *o.observe_index,
                   "; accepted: a node index >= 0 (0-based, as ParaView's Point ID) or [x, y, z]");
    }
  }
  if (auto s = out->optional_child("smoothing")) {
    o.smoothing_window = s->quantity("window", Dim::time, o.smoothing_window);
    o.smoothing_order = static_cast<int>(s->integer("order", o.smoothing_order));
    s->done();
    UROSIM_CHECK(o.smoothing_window > 0, s->path_of("window"), ": ", o.smoothing_window,
                 " s; accepted: > 0 s");
    UROSIM_CHECK(o.smoothing_order >= 0 && o.smoothing_order <= 8, s->path_of("order"), ": ",
                 o.smoothing_order, "; accepted: 0 to 8 (3 is the usual choice)");
  }
  if (out->has("snapshots")) {
    o.snapshots = out->quantities("snapshots", Dim::time);
    for (double t : o.snapshots)
      UROSIM_CHECK(t >= 0, out->path_of("snapshots"), ": ", t, " s; accepted: times >= 0 s");
    std::sort(o.snapshots.begin(), o.snapshots.end());
  }
  return o;
}

RingFigures ring_figures(const MeshRing& ring, std::span<const double> x) {
  RingFigures f;
  // The centre: the mean of the section's nodes (of its contours when it lists no others).
  std::vector<int> all = ring.nodes;
  if (all.empty()) {
    all = ring.lumen;
    all.insert(all.end(), ring.outer.begin(), ring.outer.end());
  }
  if (all.empty()) return f;
  for (int n : all)
    for (int c = 0; c < 3; ++c)
      f.centre[c] += x[3 * n + c];
  for (double& c : f.centre)
    c /= static_cast<double>(all.size());
  const auto [e1, e2] = plane_basis(ring.tangent);
  const auto in_plane = [&](int n) {
    const P3 p = node(x, n);
    const P3 d{p[0] - f.centre[0], p[1] - f.centre[1], p[2] - f.centre[2]};
    return std::array<double, 2>{dot(d, e1), dot(d, e2)};
  };
  const auto mean_radius = [&](const std::vector<int>& contour) {
    double sum = 0;
    for (int n : contour) {
      const auto q = in_plane(n);
      sum += std::hypot(q[0], q[1]);
    }
    return contour.empty() ? 0.0 : sum / static_cast<double>(contour.size());
  };
  f.outer_radius = mean_radius(ring.outer);
  f.lumen_radius = mean_radius(ring.lumen);
  if (ring.lumen.size() >= 3) {
    double twice = 0;
    auto prev = in_plane(ring.lumen.back());
    for (int n : ring.lumen) {
      const auto q = in_plane(n);
      twice += prev[0] * q[1] - q[0] * prev[1];
      prev = q;
    }
    f.lumen_area = 0.5 * std::abs(twice);
  }
  return f;
}

double probe_contact_pressure(const ContactView& contact, std::span<const double> node_arc,
                              double arc_length, double half_band) {
  double force = 0, area = 0;
  const std::size_t n =
      std::min(contact.faces.size(), std::min(contact.face_force.size(), contact.face_area.size()));
  const double reach = half_band * (1 + 1e-12);
  for (std::size_t f = 0; f < n; ++f) {
    if (contact.face_force[f] == 0) continue;
    double s = 0;
    for (int v : contact.faces[f])
      s += static_cast<std::size_t>(v) < node_arc.size() ? node_arc[v] : kNaN;
    s /= 3;
    if (!(std::abs(s - arc_length) <= reach)) continue;  // NaN (off the rings) fails too
    force += contact.face_force[f];
    area += contact.face_area[f];
  }
  return area > 0 ? force / area : 0.0;
}

UreterDiagnostics::UreterDiagnostics(const TetMesh& mesh, UreterOutputOptions options)
    : mesh_(mesh), options_(std::move(options)) {
  const auto& rings = mesh.rings;
  node_arc_.assign(mesh.num_nodes(), kNaN);
  for (const MeshRing& ring : rings) {
    const RingFigures f = ring_figures(ring, mesh.x);
    ref_.push_back({f.lumen_area, f.outer_radius, f.outer_radius - f.lumen_radius, f.centre});
    for (int n : ring.nodes)
      node_arc_[n] = ring.arc_length;
    for (const auto* contour : {&ring.lumen, &ring.outer})
      for (int n : *contour)
        node_arc_[n] = ring.arc_length;
  }
  UROSIM_CHECK(options_.probes.empty() || !rings.empty(),
               "output.probes: the mesh has no section rings to place probes on; accepted: "
               "generate: tube or ureter, or a Gmsh file with ring_NNNN node sets");
  // The local ring spacing: half the distance between a ring's neighbours (one-sided at the ends).
  const auto spacing = [&](std::size_t k) {
    if (rings.size() < 2) return kInf;
    if (k == 0) return rings[1].arc_length - rings[0].arc_length;
    if (k + 1 == rings.size()) return rings[k].arc_length - rings[k - 1].arc_length;
    return 0.5 * (rings[k + 1].arc_length - rings[k - 1].arc_length);
  };
  for (std::size_t p = 0; p < options_.probes.size(); ++p) {
    const ProbeSpec& s = options_.probes[p];
    const std::string key = cat("output.probes.", p);
    std::size_t best = 0;
    double arc = 0;
    if (s.at) {
      double d_best = kInf;
      for (std::size_t k = 0; k < rings.size(); ++k) {
        const double d = distance(rings[k].centre, *s.at);
        if (d < d_best) d_best = d, best = k;
      }
      arc = rings[best].arc_length;
    } else {
      arc = *s.arc_length;
      const double lo = rings.front().arc_length - 0.5 * spacing(0);
      const double hi = rings.back().arc_length + 0.5 * spacing(rings.size() - 1);
      UROSIM_CHECK(arc >= lo && arc <= hi, key, ".arc_length: ", arc,
                   " cm is off the mesh; accepted: ", rings.front().arc_length, " to ",
                   rings.back().arc_length, " cm (the rings' arc lengths)");
      double d_best = kInf;
      for (std::size_t k = 0; k < rings.size(); ++k)
        if (std::abs(rings[k].arc_length - arc) < d_best)
          d_best = std::abs(rings[k].arc_length - arc), best = k;
    }
    probe_arc_.push_back(arc);
    probe_ring_.push_back(static_cast<int>(best));
    probe_half_band_.push_back(0.5 * spacing(best));
  }
  probe_mmhg_.resize(options_.probes.size());
  probe_radius_change_.resize(options_.probes.size());
  probe_fraction_.resize(options_.probes.size());
  last_probe_.assign(options_.probes.size(), 0.0);

  if (options_.observe_index) {
    UROSIM_CHECK(*options_.observe_index < mesh.num_nodes(),
                 "output.observe_node: ", *options_.observe_index,
                 " is not a node; accepted: 0 to ", mesh.num_nodes() - 1,
                 " (0-based) or [x, y, z] cm");
    observe_node_ = static_cast<int>(*options_.observe_index);
  } else if (options_.observe_point) {
    double d_best = kInf;
    for (int n = 0; n < mesh.num_nodes(); ++n) {
      const double d = distance(node(mesh.x, n), *options_.observe_point);
      if (d < d_best) d_best = d, observe_node_ = n;
    }
  }
  if (observe_node_ >= 0)
    for (int e = 0; e < mesh.num_tets(); ++e)
      if (std::find(mesh.tets[e].begin(), mesh.tets[e].end(), observe_node_) != mesh.tets[e].end())
        observe_elements_.push_back(e);
  min_fraction_ = kInf;
  min_gap_ = kInf;
}

void UreterDiagnostics::open(const std::filesystem::path& out) {
  out_ = out;
  if (has_rings())
    rings_csv_.emplace(out / "rings.part.csv",
                       std::vector<std::string>{"time_s", "ring", "arc_length_cm", "lumen_area_cm2",
                                                "lumen_area_fraction", "outer_radius_change_cm",
                                                "centre_drift_cm"});
  if (!options_.probes.empty()) {
    std::vector<std::string> columns{"time_s"};
    for (const auto& p : options_.probes)
      for (const char* what :
           {"_contact_pressure_mmHg", "_outer_radius_change_cm", "_lumen_area_fraction"})
        columns.push_back(p.name + what);
    probes_csv_.emplace(out / "probes.part.csv", columns);
  }
}

void UreterDiagnostics::sample(double t, std::span<const double> x,
                               const std::optional<ContactView>& contact,
                               std::span<const double> element_von_mises) {
  ++samples_;
  times_.push_back(t);
  const auto& rings = mesh_.rings;
  last_rings_.resize(rings.size());
  int closed = 0;
  for (std::size_t k = 0; k < rings.size(); ++k) {
    const RingFigures f = ring_figures(rings[k], x);
    const RingRef& r = ref_[k];
    RingSample& s = last_rings_[k];
    s.lumen_area = f.lumen_area;
    s.lumen_area_fraction = r.area > 0 ? f.lumen_area / r.area : 1.0;
    s.outer_radius_change = f.outer_radius - r.outer_radius;
    s.centre_drift = distance(f.centre, r.centre);
    s.closed = s.lumen_area_fraction < kClosedFraction;
    closed += s.closed;
    max_drift_ = std::max(max_drift_, s.centre_drift);
    min_fraction_ = std::min(min_fraction_, s.lumen_area_fraction);
    max_inward_ = std::max(max_inward_, -s.outer_radius_change);
    if (r.outer_radius > 0)
      max_reduction_ = std::max(max_reduction_, -100 * s.outer_radius_change / r.outer_radius);
    if (rings_csv_)
      rings_csv_->row({t, static_cast<double>(k), rings[k].arc_length, s.lumen_area,
                       s.lumen_area_fraction, s.outer_radius_change, s.centre_drift});
  }
  max_closed_ = std::max(max_closed_, closed);

  if (contact) {
    any_contact_ = true;
    min_gap_ = std::min(min_gap_, contact->min_signed_gap);
    contact_energy_ = contact->energy;
  }
  std::vector<double> row{t};
  for (std::size_t p = 0; p < options_.probes.size(); ++p) {
    last_probe_[p] =
        contact ? probe_contact_pressure(*contact, node_arc_, probe_arc_[p], probe_half_band_[p])
                : 0.0;
    const RingSample& s = last_rings_[probe_ring_[p]];
    probe_mmhg_[p].push_back(last_probe_[p] / ba_per_mmhg());
    probe_radius_change_[p].push_back(s.outer_radius_change);
    probe_fraction_[p].push_back(s.lumen_area_fraction);
    row.insert(row.end(), {probe_mmhg_[p].back(), s.outer_radius_change, s.lumen_area_fraction});
  }
  if (probes_csv_) probes_csv_->row(row);

  if (observe_node_ >= 0 && !element_von_mises.empty() && !observe_elements_.empty()) {
    double sum = 0;
    for (int e : observe_elements_)
      sum += element_von_mises[e];
    observe_vm_ = sum / static_cast<double>(observe_elements_.size());
    observe_vm_peak_ = std::max(observe_vm_peak_, observe_vm_);
  }
}

namespace {

// The smoothed series of one probe: the window in time over the mean sample interval (the
// samples lie within one solid step of a uniform grid, which the filter assumes).
std::vector<double> smooth(const std::vector<double>& t, const std::vector<double>& y,
                           const UreterOutputOptions& o) {
  if (y.empty()) return {};
  const double interval = t.size() > 1 ? (t.back() - t.front()) / (t.size() - 1) : 0.0;
  const int window = savitzky_golay_samples(o.smoothing_window, interval, o.smoothing_order);
  return savitzky_golay(y, window, o.smoothing_order);
}

}  // namespace

std::map<std::string, double> UreterDiagnostics::results() const {
  std::map<std::string, double> r;
  if (has_rings() && samples_ > 0) {
    r["max_centre_drift_cm"] = max_drift_;
    r["min_lumen_area_fraction"] = min_fraction_;
    r["max_outer_radial_displacement_cm"] = max_inward_;
    r["max_diameter_reduction_percent"] = max_reduction_;
    r["max_closed_rings"] = max_closed_;
  }
  if (any_contact_) {
    for (std::size_t p = 0; p < options_.probes.size(); ++p) {
      const std::string& name = options_.probes[p].name;
      const auto& raw = probe_mmhg_[p];
      const auto smoothed = smooth(times_, raw, options_);
      const PulseMetrics m = pulse_metrics(times_, smoothed);
      const double peak =
          smoothed.empty() ? 0 : *std::max_element(smoothed.begin(), smoothed.end());
      const double raw_peak = raw.empty() ? 0 : *std::max_element(raw.begin(), raw.end());
      r[name + "_peak_contact_pressure_mmHg"] = peak;
      r[name + "_peak_contact_pressure_raw_mmHg"] = raw_peak;
      r[name + "_peak_time_s"] = m.valid ? m.peak_time : 0.0;
      r[name + "_resting_contact_pressure_mmHg"] = m.valid ? m.resting : 0.0;
      r[name + "_pulse_duration_s"] = m.valid ? m.pulse_duration_s : 0.0;
      r[name + "_pulse_half_width_s"] = m.valid ? m.pulse_half_width_s : 0.0;
      r[name + "_pulse_complete"] = m.valid && m.complete ? 1.0 : 0.0;
      if (p == 0) {
        r["peak_contact_pressure_mmHg"] = peak;
        r["pulse_duration_s"] = r[name + "_pulse_duration_s"];
        r["pulse_half_width_s"] = r[name + "_pulse_half_width_s"];
      }
    }
    if (std::isfinite(min_gap_)) {
      r["min_signed_gap_cm"] = min_gap_;
      double wall = 0;
      for (const RingRef& ref : ref_)
        wall += ref.wall;
      if (!ref_.empty() && wall > 0)
        r["min_gap_over_wall_thickness"] = min_gap_ / (wall / ref_.size());
    }
  }
  if (observe_node_ >= 0 && samples_ > 0) {
    r["observe_node_von_mises_peak"] = observe_vm_peak_;
    r["observe_node_von_mises_end"] = observe_vm_;
  }
  return r;
}

void UreterDiagnostics::finish(const std::filesystem::path& out, Summary& summary) {
  namespace fs = std::filesystem;
  rings_csv_.reset();
  probes_csv_.reset();
  if (has_rings()) {
    if (fs::exists(out / "rings.part.csv")) fs::rename(out / "rings.part.csv", out / "rings.csv");
    summary.set("files", "rings", "rings.csv");
  }
  if (!options_.probes.empty()) {
    std::vector<std::string> columns{"time_s"};
    std::vector<std::vector<double>> smoothed;
    for (std::size_t p = 0; p < options_.probes.size(); ++p) {
      const std::string& name = options_.probes[p].name;
      for (const char* what : {"_contact_pressure_mmHg", "_contact_pressure_smoothed_mmHg",
                               "_outer_radius_change_cm", "_lumen_area_fraction"})
        columns.push_back(name + what);
      smoothed.push_back(smooth(times_, probe_mmhg_[p], options_));
    }
    {
      CsvWriter csv(out / "probes.csv.tmp", columns);
      std::vector<double> row;
      for (std::size_t i = 0; i < times_.size(); ++i) {
        row.assign(1, times_[i]);
        for (std::size_t p = 0; p < options_.probes.size(); ++p)
          row.insert(row.end(), {probe_mmhg_[p][i], smoothed[p][i], probe_radius_change_[p][i],
                                 probe_fraction_[p][i]});
        csv.row(row);
      }
    }
    fs::rename(out / "probes.csv.tmp", out / "probes.csv");
    std::error_code ec;
    fs::remove(out / "probes.part.csv", ec);
    summary.set("files", "probes", "probes.csv");
    summary.set("smoothing", "method", "savitzky_golay");
    summary.set("smoothing", "window_s", options_.smoothing_window);
    summary.set("smoothing", "order", static_cast<long>(options_.smoothing_order));
    const double interval =
        times_.size() > 1 ? (times_.back() - times_.front()) / (times_.size() - 1) : 0.0;
    summary.set("smoothing", "window_samples",
                static_cast<long>(savitzky_golay_samples(options_.smoothing_window, interval,
                                                         options_.smoothing_order)));
    for (std::size_t p = 0; p < options_.probes.size(); ++p) {
      summary.set("probes", options_.probes[p].name + "_arc_length_cm", probe_arc_[p]);
      summary.set("probes", options_.probes[p].name + "_ring", static_cast<long>(probe_ring_[p]));
    }
    if (!any_contact_)
      log_info("solid: output.probes read no contact pressure: the scene has no contact effect");
  }
  for (const auto& [key, value] : results())
    summary.result(key, value);
  if (observe_node_ >= 0) {
    summary.set("definitions", "observe_node_von_mises_peak",
                "mean of the von Mises stress of the elements around the observation node "
                "(output.observe_node; thesis Fig 4.7), largest over the samples (_end: the last)");
    summary.set("observe_node", "index", static_cast<long>(observe_node_));
    for (int c = 0; c < 3; ++c)
      summary.set("observe_node", std::string(1, "xyz"[c]) + "_cm", mesh_.x[3 * observe_node_ + c]);
  }
  if (any_contact_) summary.set("energy", "contact_energy", contact_energy_);
  if (has_rings() || !options_.probes.empty()) {
    const std::string half_band = "half the local ring spacing";
    summary.set("definitions", "peak_contact_pressure_mmHg",
                "largest Savitzky-Golay-smoothed contact pressure at the first probe: the contact "
                "forces of the lumen faces whose centroid lies within " +
                    half_band +
                    " of the probe's arc length, over the current area of those "
                    "faces carrying force (thesis 5.5.2)");
    summary.set("definitions", "pulse_duration_s",
                "full width of the smoothed pulse above its resting level (thesis L.1817): from "
                "where it rises through resting + 2% of the amplitude before the peak to where it "
                "falls through it after; resting = the smaller of the medians of the first and "
                "last 10% of the samples; crossings interpolated linearly, clipped at the run's "
                "ends (<probe>_pulse_complete 0)");
    summary.set("definitions", "pulse_half_width_s",
                "full width of the smoothed pulse at resting + half its amplitude");
    summary.set("definitions", "max_outer_radial_displacement_cm",
                "largest inward change of a ring's mean outer radius (about its current centre, "
                "in the plane normal to its reference tangent) over rings and samples");
    summary.set("definitions", "max_diameter_reduction_percent",
                "the same change as a percentage of the ring's reference outer radius");
    summary.set("definitions", "min_lumen_area_fraction",
                "smallest lumen area (shoelace of the projected lumen nodes) over its reference "
                "area; closed below 0.06 (0.12 of 2 mm^2, thesis 1.5.2)");
    summary.set("definitions", "max_centre_drift_cm",
                "largest distance of a ring's centre (mean of its nodes) from its reference");
  }
}

}  // namespace urosim::solid
