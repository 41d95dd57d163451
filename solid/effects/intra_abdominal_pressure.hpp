#pragma once
/// Description: the intra-abdominal pressure of thesis 5.4 (Eqs 5.29-5.41, errata.md "Chapter
/// 5"): the surrounding tissue holding each cross-section of the ureter in place. For every ring
/// (MeshRing) C0 is the reference mean of its nodes and C the current mean; every node of the ring
/// gets the same force toward C0:
/// - `law: spring` (default; Eqs 5.38-5.40 as printed, f = Force (n . dis)): f = K (C0 - C) with
///   K = pressure x area_per_node per cm of drift (Eq 5.41: 4000 Ba x 0.025 cm2 -> 100 dyn/cm);
/// - `law: constant` (the text's "constant intra-abdominal force of around 100 dynes", L.1801):
///   f = F (C0 - C) / sqrt(|C0 - C|^2 + smoothing^2) with F = pressure x area_per_node, a constant
///   magnitude toward C0, smoothed near zero drift so the force is continuous.
/// The drift is the full 3D one (Eq 5.34): the axial component is restored too, so the effect also
/// holds the sections' positions along the centre line (unlike the contraction, which acts in the
/// section plane). Dead toward the reference centres; `load_factor` multiplies the force.
///
/// Usage:
///   - intra_abdominal_pressure: {}                                  # spring, 4000 Ba x 0.025 cm2
///   - intra_abdominal_pressure: {law: constant, force: 100 dyn, smoothing: 0.01 cm}
///   keys: pressure (4000 Ba, the resting pressure) or force (instead of pressure x area_per_node;
///   for the spring, K = force per cm of drift, as Eq 5.38 multiplies Force by dis in cm),
///   area_per_node (0.025 cm2, with pressure), law (spring | constant), smoothing (0.01 cm;
///   constant only).
///   results: iap_stiffness_dyn_per_cm_per_node (spring) or iap_force_per_node_dyn (constant);
///   iap_max_drift: the largest centre drift |C0 - C| seen over the steps (cm).
#include "solid/effects/section_loads.hpp"
#include "solid/effects/solid_effect.hpp"

namespace urosim::solid {

class IntraAbdominalPressure final : public SolidEffect {
 public:
  IntraAbdominalPressure(const Node& node, const SolidModel& model);
  std::string label() const override { return "intra_abdominal_pressure"; }
  unsigned hooks() const override { return kExternalForce; }
  void add_forces(const SolidState& state, double t, double load_factor,
                  std::span<double> f) override;
  void results(std::map<std::string, double>& out) const override;

  /// Spring: K (dyn/cm per node); constant: F (dyn per node).
  double force() const { return force_; }

 private:
  bool spring_ = true;
  double force_ = 0;      // K (dyn/cm) or F (dyn), per node
  double smoothing_ = 0;  // cm, constant law
  SectionRings rings_;
  double max_drift_ = 0;  // cm
};

}  // namespace urosim::solid
