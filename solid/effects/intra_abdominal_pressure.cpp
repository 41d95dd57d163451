#include "solid/effects/intra_abdominal_pressure.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace urosim::solid {

IntraAbdominalPressure::IntraAbdominalPressure(const Node& node, const SolidModel& model)
    : rings_(section_rings(model.mesh(), node.path(), "intra-abdominal pressure")) {
  spring_ = node.choice("law", {"spring", "constant"}, "spring") == "spring";
  const bool has_pressure = node.has("pressure"), has_force = node.has("force");
  UROSIM_CHECK(!(has_pressure && has_force), node.path(),
               ": pressure and force both set the load; give one");
  if (has_force) {
    UROSIM_CHECK(!node.has("area_per_node"), node.path_of("area_per_node"),
                 ": only applies with pressure (the force is already per node)");
    force_ = node.quantity("force", Dim::force);
    UROSIM_CHECK(force_ > 0, node.path_of("force"), ": ", force_, " dyn; accepted: > 0");
  } else {
    // Eq 5.41: the resting pressure times the thesis's area per surface node.
    const double p = node.quantity("pressure", Dim::pressure, 4000.0);
    const double area = node.quantity("area_per_node", Dim::area, 0.025);
    UROSIM_CHECK(p > 0, node.path_of("pressure"), ": ", p, " Ba; accepted: > 0");
    UROSIM_CHECK(area > 0, node.path_of("area_per_node"), ": ", area, " cm2; accepted: > 0");
    force_ = p * area;  // spring: per cm of drift (Eqs 5.38-5.40 multiply Force by dis)
  }
  if (spring_) {
    UROSIM_CHECK(!node.has("smoothing"), node.path_of("smoothing"),
                 ": only applies with law: constant (the spring is already smooth)");
  } else {
    smoothing_ = node.quantity("smoothing", Dim::length, 0.01);
    UROSIM_CHECK(smoothing_ > 0, node.path_of("smoothing"), ": ", smoothing_,
                 " cm; accepted: > 0 (zero would make the force jump at zero drift)");
  }
  node.done();
}

void IntraAbdominalPressure::add_forces(const SolidState& state, double, double load_factor,
                                        std::span<double> f) {
  for (int k = 0; k < rings_.size(); ++k) {
    const auto nodes = rings_.nodes_of(k);
    const Vec3 drift = rings_.centre0[k] - section_centre(state.x, nodes);  // C0 - C
    const double d = drift.norm();
    max_drift_ = std::max(max_drift_, d);
    const double scale =
        spring_ ? force_ : force_ / std::sqrt(d * d + smoothing_ * smoothing_);  // Eq 5.38-5.40
    const Vec3 fn = load_factor * scale * drift;
    for (int n : nodes)
      for (int i = 0; i < 3; ++i)
        f[3 * n + i] += fn[i];
  }
}

void IntraAbdominalPressure::results(std::map<std::string, double>& out) const {
  out[spring_ ? "iap_stiffness_dyn_per_cm_per_node" : "iap_force_per_node_dyn"] = force_;
  out["iap_max_drift"] = max_drift_;
}

}  // namespace urosim::solid
