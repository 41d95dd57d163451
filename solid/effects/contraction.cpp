#include "solid/effects/contraction.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "solid/effects/registry.hpp"

namespace urosim::solid {

namespace {
double positive(const Node& node, const std::string& key, Dim dim, double fallback,
                const char* unit) {
  const double v = node.quantity(key, dim, fallback);
  UROSIM_CHECK(v > 0, node.path_of(key), ": ", v, " ", unit, "; accepted: a value > 0");
  return v;
}
double positive(const Node& node, const std::string& key, Dim dim, const char* unit) {
  const double v = node.quantity(key, dim);
  UROSIM_CHECK(v > 0, node.path_of(key), ": ", v, " ", unit, "; accepted: a value > 0");
  return v;
}
}  // namespace

Contraction::Contraction(const Node& node, const SolidModel& model) {
  const TetMesh& mesh = model.mesh();
  rings_ = section_rings(mesh, node.path(), "a contraction");

  // The name keeps two contractions (A and B of chapter 6) apart in the summary.
  label_ = "contraction";
  prefix_ = "contraction_";
  if (node.has("name")) {
    const std::string name = node.text("name");
    const bool plain = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    });
    UROSIM_CHECK(plain, node.path_of("name"), ": '", name,
                 "'; accepted: letters, digits and '_' (it becomes part of the result names)");
    label_ += " " + name;
    prefix_ += name + "_";
    name_ = name;
  }
  model_ = node.choice("model", {"constant_window", "time_window"}) == "constant_window"
               ? Model::constant_window
               : Model::time_window;

  // The load: a pressure, or the thesis's force per node (Eq 5.1 read as Force = Pressure x A).
  const bool has_pressure = node.has("pressure"), has_force = node.has("force_per_node");
  UROSIM_CHECK(has_pressure != has_force, node.path(),
               has_pressure ? ": pressure and force_per_node both set the load; give one"
                            : ": give the load as pressure or force_per_node");
  area_per_node_ = positive(node, "area_per_node", Dim::area, 0.025, "cm2");  // Eq 5.41
  pressure_ = has_pressure ? positive(node, "pressure", Dim::pressure, "Ba")
                           : positive(node, "force_per_node", Dim::force, "dyn") / area_per_node_;

  // The path: from start to end in the direction of travel.
  speed_ = positive(node, "speed", Dim::velocity, 3.5, "cm/s");
  antegrade_ = node.choice("direction", {"antegrade", "retrograde"}, "antegrade") == "antegrade";
  const double first_arc = rings_.arc.front(), last_arc = rings_.arc.back();
  // A retrograde wave from arc length 0 would leave the mesh at once: mirror the default.
  start_ = node.quantity("start", Dim::length, antegrade_ ? 0.0 : last_arc);
  start_time_ = node.quantity("start_time", Dim::time, 0.0);
  const double end = node.quantity("end", Dim::length, antegrade_ ? last_arc : first_arc);
  UROSIM_CHECK(antegrade_ ? end >= start_ : end <= start_, node.path_of("end"), ": ", end,
               " cm lies behind start (", start_, " cm) for a ",
               antegrade_ ? "antegrade" : "retrograde", " contraction; accepted: end ",
               antegrade_ ? ">=" : "<=", " start");
  path_length_ = std::abs(end - start_);
  const auto [lo, hi] = rings_.between(std::min(start_, end), std::max(start_, end));
  UROSIM_CHECK(lo < hi, node.path(), ": start (", start_, " cm) and end (", end,
               " cm) enclose no cross-section ring; the rings span ", first_arc, " to ", last_arc,
               " cm of arc length");

  const bool outer = node.choice("distribution", {"outer_traction", "thesis_all_nodes"},
                                 "outer_traction") == "outer_traction";
  remove_net_force_ = node.flag("remove_net_force", false);

  if (model_ == Model::constant_window) {
    length_ = positive(node, "length", Dim::length, 3.0, "cm");  // Table 5.1
  } else {
    // Eq 5.15 as printed makes the window m s = L / c; the errata give it its own duration.
    const bool has_window = node.has("window"), has_length = node.has("length");
    UROSIM_CHECK(!(has_window && has_length), node.path_of("window"),
                 ": window and length both set the window; give one");
    window_ = has_length ? positive(node, "length", Dim::length, "cm") / speed_
                         : positive(node, "window", Dim::time, 2.3, "s");
    // Default: the time the contraction takes from one ring to the next (s of Eq 5.15).
    if (node.has("ramp")) {
      ramp_ = positive(node, "ramp", Dim::time, "s");
    } else {
      UROSIM_CHECK(rings_.mean_spacing() > 0, node.path_of("ramp"),
                   ": the mesh's rings have no spacing, so the default ramp (ring spacing / "
                   "speed) is zero; give ramp");
      ramp_ = rings_.mean_spacing() / speed_;
    }
    const std::string window_key = has_length ? "length" : "window";
    UROSIM_CHECK(window_ >= 2 * ramp_, node.path_of(window_key), ": the window (", window_,
                 " s) is shorter than twice the ramp (", ramp_,
                 " s), so the load cannot rise and fall; accepted: window >= 2 ramp (lengthen ",
                 window_key, " or shorten ramp)");
    for (double s : rings_.arc)
      ring_start_time_.push_back(start_time_ + std::abs(s - start_) / speed_);
  }
  node.done();

  // The loaded nodes of each ring and their (reference) areas.
  std::vector<double> area;
  if (outer)
    area = tributary_areas(mesh, find_face_set(mesh, "outer", node.path_of("distribution")));
  load_start_.push_back(0);
  std::size_t widest = 0;
  for (int k = 0; k < rings_.size(); ++k) {
    const MeshRing& ring = mesh.rings[k];
    double ring_area = 0;
    for (int n : outer ? ring.outer : ring.nodes) {
      const double a = outer ? area[n] : area_per_node_;
      if (a <= 0) continue;  // an outer node off the face set carries no traction
      load_node_.push_back(n);
      load_area_.push_back(a);
      ring_area += a;
    }
    UROSIM_CHECK(k < lo || k >= hi || ring_area > 0, node.path_of("distribution"),
                 ": cross-section ring ", k + 1, " (arc length ", ring.arc_length,
                 " cm) has no outer nodes on the mesh's 'outer' face set, so outer_traction "
                 "cannot load it; use distribution: thesis_all_nodes or a mesh whose outer "
                 "surface covers the rings");
    load_start_.push_back(static_cast<int>(load_node_.size()));
    widest = std::max(widest, load_node_.size() - load_start_[k]);
  }
  scratch_.resize(3 * widest);
  loaded_.resize(widest);
}

double Contraction::front(double t) const {
  if (t < start_time_) return std::numeric_limits<double>::quiet_NaN();
  const double travelled = std::min(speed_ * (t - start_time_), path_length_);
  return antegrade_ ? start_ + travelled : start_ - travelled;
}

double Contraction::time_factor(double tau) const {
  if (tau <= 0 || tau >= window_) return 0;
  if (tau < ramp_) return tau / ramp_;
  if (tau > window_ - ramp_) return (window_ - tau) / ramp_;
  return 1;
}

void Contraction::add_forces(const SolidState& state, double t, double load_factor,
                             std::span<double> f) {
  // Path coordinate sigma = |s - start| of the loaded rings: [travelled - reach, travelled],
  // clipped to the path; for the time window, reach is the distance a window's duration covers.
  const double travelled = speed_ * (t - start_time_);
  const double reach = model_ == Model::constant_window ? length_ : speed_ * window_;
  const double lo = std::max(0.0, travelled - reach), hi = std::min(path_length_, travelled);
  if (lo > hi) return;
  const auto [first, last] = antegrade_ ? rings_.between(start_ + lo, start_ + hi)
                                        : rings_.between(start_ - hi, start_ - lo);
  double step_load = 0;
  for (int k = first; k < last; ++k) {
    const double g = model_ == Model::constant_window ? 1.0 : time_factor(t - ring_start_time_[k]);
    if (g > 0) step_load += load_ring(k, state.x, load_factor * g * pressure_, f);
  }
  peak_load_ = std::max(peak_load_, step_load);
}

double Contraction::load_ring(int k, std::span<const double> x, double scale, std::span<double> f) {
  // Eqs 5.2-5.4 (reference centre) for the constant window, Eqs 5.12-5.14 (current) otherwise.
  const Vec3 c =
      model_ == Model::constant_window ? rings_.centre0[k] : section_centre(x, rings_.nodes_of(k));
  const Vec3& axis = rings_.tangent[k];
  const int first = load_start_[k], count = load_start_[k + 1] - first;
  Vec3 resultant = Vec3::Zero();
  int loaded = 0;
  double total = 0;
  for (int j = 0; j < count; ++j) {
    const int n = load_node_[first + j];
    Vec3 d = c - Vec3(x[3 * n], x[3 * n + 1], x[3 * n + 2]);
    d -= d.dot(axis) * axis;  // in the section plane: circular muscle only
    const double len = d.norm();
    Vec3 fn = Vec3::Zero();
    if (len > 0) {  // a node at the centre has no inward direction
      const double magnitude = scale * load_area_[first + j];
      fn = (magnitude / len) * d;
      total += magnitude;
      ++loaded;
    }
    resultant += fn;
    loaded_[j] = len > 0;
    for (int i = 0; i < 3; ++i)
      scratch_[3 * j + i] = fn[i];
  }
  // Eqs 5.23-5.28 (errata): spread the section's resultant back over its loaded nodes.
  const Vec3 correction =
      remove_net_force_ && loaded > 0 ? Vec3(resultant / loaded) : Vec3(Vec3::Zero());
  for (int j = 0; j < count; ++j) {
    if (!loaded_[j]) continue;
    const int n = load_node_[first + j];
    for (int i = 0; i < 3; ++i)
      f[3 * n + i] += scratch_[3 * j + i] - correction[i];
  }
  return total;
}

void Contraction::results(std::map<std::string, double>& out) const {
  out[prefix_ + "pressure_Ba"] = pressure_;
  out[prefix_ + "force_per_node_dyn"] = pressure_ * area_per_node_;
  if (model_ == Model::constant_window) {
    out[prefix_ + "length"] = length_;
  } else {
    out[prefix_ + "window_s"] = window_;
    out[prefix_ + "ramp_s"] = ramp_;
  }
  out[prefix_ + "peak_load_dyn"] = peak_load_;
}

}  // namespace urosim::solid
