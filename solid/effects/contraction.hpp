#pragma once
/// Description: a peristaltic contraction of the circular muscle (thesis 5.3, errata.md "Chapter
/// 5"): an inward load on the cross-section rings of the mesh (MeshRing) that travels along the
/// centre line at `speed`, selected by arc length (the thesis used the global z, the same for a
/// straight tube). Two models:
/// - `constant_window` (5.3.1, Eqs 5.1-5.11): a window of `length` whose front is at
///   s_front(t) = start + speed (t - start_time) (start - ... retrograde) loads every ring with arc
///   length in [s_front - length, s_front] fully; the centre is the ring's reference centre
///   (Eqs 5.2-5.4).
/// - `time_window` (5.3.2, Eq 5.15 read with the errata): ring k starts at
///   t_k = start_time + |s_k - start| / speed and is loaded by the trapezoid g(t - t_k): up over
///   `ramp`, held, down over `ramp`, ending `window` after t_k; the centre is the current mean of
///   the ring's nodes (Eqs 5.12-5.14).
/// Only rings on the path, from `start` to `end` in the travel direction, are ever loaded: the
/// wave enters at `start` and leaves through `end`.
///
/// The load is a pressure p (`pressure`, or `force_per_node` f with p = f / area_per_node, Eq 5.1
/// read as Force = Pressure x A). `distribution: outer_traction` (default) spreads p over the
/// outer surface of each loaded ring: its outer nodes get p x their tributary area of the mesh's
/// "outer" face set (a third of each face, Eq 2.46), so a ring carries the pressure on its band of
/// the surface. `thesis_all_nodes` gives every node of the section p x area_per_node, the thesis's
/// per-node loading (L.1639). Magnitudes are dead (reference areas); directions follow the current
/// positions: from the node toward the section centre, projected onto the section plane (normal to
/// the ring's reference tangent), because circular muscle squeezes the section and the thesis
/// models only the circular muscle (L.1620); the 3D vector of Eqs 5.6-5.8 has an axial part only
/// through the drift of the centre. `remove_net_force: true` subtracts each section's resultant
/// over its loaded nodes (the errata's reading of Eqs 5.23-5.28), so a contraction cannot push
/// the section sideways. `load_factor` (the quasi-static ramp) multiplies everything.
///
/// label() is "contraction <name>" when named, "contraction" otherwise; results are prefixed
/// "contraction_<name>_". Two contractions with the same name would share their label and result
/// keys: the driver cannot tell them apart, so give each its own name (this effect cannot see the
/// others; duplicate labels are for the scene reader to reject).
///
/// Usage:
///   - contraction: {name: A, model: constant_window, force_per_node: 1200 dyn, length: 3 cm,
///                   speed: 3.5 cm/s, start: 0 cm, start_time: 0 s}
///   - contraction: {name: B, model: time_window, pressure: 48000 Ba, window: 2.3 s,
///                   direction: retrograde, start: 21 cm, end: 5 cm, remove_net_force: true}
///   keys: model (required), pressure | force_per_node (exactly one), area_per_node (0.025 cm2,
///   Eq 5.41), speed (3.5 cm/s), start (0 cm; retrograde: the mesh's end), start_time (0 s),
///   direction (antegrade: toward increasing arc length | retrograde), end (the mesh's end in the
///   travel direction), distribution (outer_traction | thesis_all_nodes), remove_net_force
///   (false); constant_window: length (3 cm, Table 5.1); time_window: window (2.3 s) or length
///   (window = length / speed, Eq 5.15 as printed), ramp (ring spacing / speed).
///   results (prefix contraction_<name>_): pressure_Ba, force_per_node_dyn (p x area_per_node),
///   length (constant_window) or window_s and ramp_s (time_window), peak_load_dyn (the largest
///   sum over a step of the inward node loads' magnitudes, before any net-force removal).
#include <vector>

#include "solid/effects/section_loads.hpp"
#include "solid/effects/solid_effect.hpp"

namespace urosim::solid {

class Contraction final : public SolidEffect {
 public:
  enum class Model { constant_window, time_window };

  Contraction(const Node& node, const SolidModel& model);
  std::string label() const override { return label_; }
  unsigned hooks() const override { return kExternalForce; }
  void add_forces(const SolidState& state, double t, double load_factor,
                  std::span<double> f) override;
  void results(std::map<std::string, double>& out) const override;

  double pressure() const { return pressure_; }      ///< Ba
  const std::string& name() const { return name_; }  ///< "" when unnamed
  /// The wave's front at time t: start +- speed (t - start_time) along its path, held at `end`
  /// once it has left (cm of arc length); NaN before start_time.
  double front(double t) const;
  double window() const { return window_; }  ///< s (time_window)
  double ramp() const { return ramp_; }      ///< s (time_window)
  /// The time-window load factor g(tau) of Eq 5.15 (errata), tau = t - t_k: 0 before, tau / ramp
  /// on [0, ramp], 1 on [ramp, window - ramp], (window - tau) / ramp on [window - ramp, window].
  double time_factor(double tau) const;

 private:
  /// Adds ring k's inward load, `scale` (Ba) x each node's area, to f; returns the sum of |f|.
  double load_ring(int k, std::span<const double> x, double scale, std::span<double> f);

  std::string name_, label_, prefix_;
  Model model_ = Model::constant_window;
  double pressure_ = 0, area_per_node_ = 0, speed_ = 0;
  double start_ = 0, start_time_ = 0, path_length_ = 0;
  bool antegrade_ = true, remove_net_force_ = false;
  double length_ = 0;             // constant_window: window length (cm)
  double window_ = 0, ramp_ = 0;  // time_window (s)
  SectionRings rings_;
  std::vector<double> ring_start_time_;  // time_window: t_k (s)
  // Loaded nodes of ring k: load_node_[load_start_[k] .. load_start_[k + 1]), each with its area.
  std::vector<int> load_start_, load_node_;
  std::vector<double> load_area_;
  std::vector<double> scratch_;  // 3 per loaded node of one ring: no allocation per step
  std::vector<char> loaded_;     // per loaded node of one ring: it has an inward direction
  double peak_load_ = 0;         // largest sum of |f| over a step (dyn)
};

}  // namespace urosim::solid
