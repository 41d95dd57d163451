#pragma once
/// The ureter's diagnostics of a solid run (thesis 5.5): per section ring the lumen area, the
/// outer radius and the drift of the centre (Figs 5.3, 5.7), the contact pressure at probes along
/// the centre line (Figs 5.4-5.6, smoothed by Savitzky-Golay), and the von Mises stress at one
/// observation node (Fig 4.7). Ring figures exist only when the mesh has section rings; a mesh
/// without them costs nothing.
///
/// Scene keys (under output:, all optional):
///   probes: [{name: mid, arc_length: 11.3 cm}, {name: b, at: [0, 0, 10.5 cm]}]
///            `at` takes the arc length of the nearest ring centre (reference state).
///   observe_node: 1234 | [x, y, z]   a 0-based node index (ParaView's Point ID), or the node
///                                     nearest to a point (cm)
///   smoothing: {window: 0.2 s, order: 3}   the Savitzky-Golay filter of the probe pressures
///   snapshots: [0.5 s, 1 s, 1.5 s, 2.5 s]  extra field outputs at these times (Fig 5.8)
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/field_writer.hpp"
#include "common/scene.hpp"
#include "common/summary.hpp"
#include "solid/mesh.hpp"
#include "solid/solid_solver.hpp"

namespace urosim::solid {

/// One probe of output.probes, as the scene gives it.
struct ProbeSpec {
  std::string name;
  std::optional<double> arc_length;         ///< cm along the centre line
  std::optional<std::array<double, 3>> at;  ///< cm; mapped to the nearest ring centre
};

/// The ureter output settings of the scene's output: block.
struct UreterOutputOptions {
  std::vector<ProbeSpec> probes;
  std::optional<long> observe_index;                   ///< 0-based node index
  std::optional<std::array<double, 3>> observe_point;  ///< cm: the nearest node
  double smoothing_window = 0.2;                       ///< s
  int smoothing_order = 3;
  std::vector<double> snapshots;  ///< s, increasing
};

/// Reads output.probes, output.observe_node, output.smoothing and output.snapshots (each checked,
/// unknown keys of a probe or of smoothing rejected). Call it on the same root Node before
/// read_solid_setup: the keys are then known to the output block's done().
/// @throws InputError naming the key
UreterOutputOptions read_ureter_output(const Node& root);

/// What the diagnostics read of the lumen's contact effect (Contact, "contact"), per step.
struct ContactView {
  std::span<const std::array<int, 3>> faces;  ///< the contact surface's triangles (node indices)
  std::span<const double> face_force;         ///< per face: normal contact force (dyn)
  std::span<const double> face_area;          ///< per face: current area (cm^2)
  double min_signed_gap = 0;                  ///< cm; negative: penetration
  double energy = 0;                          ///< penalty energy (erg)
};

/// THE ONE PLACE where the contact effect is hooked in (solid/contact_hook.cpp): the view of the
/// run's contact effect, or nullopt when the scene has none.
std::optional<ContactView> find_contact(const SolidSolver& solver);

/// Figures of one ring in one configuration x, in the plane normal to the ring's reference
/// tangent through the ring's current centre.
struct RingFigures {
  std::array<double, 3> centre{};  ///< mean of the ring's node positions (cm)
  /// |shoelace area| of the lumen polygon, projected (cm^2). A folded (self-intersecting) lumen
  /// gives the net signed area of its loops; contact keeps the lumen from crossing itself, so
  /// this simple measure suffices.
  double lumen_area = 0;
  double outer_radius = 0;  ///< mean in-plane distance of the outer nodes from the centre (cm)
  double lumen_radius = 0;  ///< mean in-plane distance of the lumen nodes from the centre (cm)
};
RingFigures ring_figures(const MeshRing& ring, std::span<const double> x);

/// The pressure (Ba) a probe at `arc_length` reads: the sum of the contact forces of the faces
/// whose centroid's arc length (the mean of its nodes' ring arc lengths; `node_arc` per node, NaN
/// for a node on no ring) lies within `half_band` of it, over the sum of the current areas of
/// those of them that carry a non-zero force (the contact forces by area of 5.5.2). 0 when none
/// carries force.
double probe_contact_pressure(const ContactView& contact, std::span<const double> node_arc,
                              double arc_length, double half_band);

/// The samples of a run and what summary.yaml reports of them.
class UreterDiagnostics {
 public:
  /// Resolves the probes (an `at` point to the nearest ring's arc length) and the observation
  /// node. @throws InputError for probes on a mesh without rings, a node index out of range.
  UreterDiagnostics(const TetMesh& mesh, UreterOutputOptions options);

  bool has_rings() const { return !ref_.empty(); }
  const UreterOutputOptions& options() const { return options_; }
  /// The observation node (0-based), -1 when none.
  int observe_node() const { return observe_node_; }

  /// Opens <out>/rings.part.csv and <out>/probes.part.csv (live, flushed per row). finish()
  /// renames them: a run that failed leaves only the .part files.
  void open(const std::filesystem::path& out);

  /// One sample at time t of positions x: ring figures, probe pressures (from `contact`, none
  /// when nullopt), and the observation node's von Mises from the per-element von Mises.
  void sample(double t, std::span<const double> x, const std::optional<ContactView>& contact,
              std::span<const double> element_von_mises);

  /// The figures of the last sample (tests).
  struct RingSample {
    double lumen_area = 0, lumen_area_fraction = 0, outer_radius_change = 0, centre_drift = 0;
    bool closed = false;  ///< lumen_area_fraction < kClosedFraction
  };
  const std::vector<RingSample>& last_rings() const { return last_rings_; }
  /// The observation node's von Mises stress at the last sample (Ba; 0 without one).
  double observe_von_mises() const { return observe_vm_; }
  /// Per probe: the last sample's contact pressure (Ba).
  const std::vector<double>& last_probe_pressures() const { return last_probe_; }
  /// Per probe: its arc length (cm) and the ring it follows (nearest).
  double probe_arc_length(std::size_t p) const { return probe_arc_[p]; }
  int probe_ring(std::size_t p) const { return probe_ring_[p]; }

  /// A lumen "closed": below 6% of its open area (thesis 1.5.2: 0.12 mm^2 closed at rest, 2 mm^2
  /// at full diuresis).
  static constexpr double kClosedFraction = 0.06;

  /// After the run: smooths the probe pressures, writes <out>/probes.csv (time_s, per probe
  /// <name>_contact_pressure_mmHg raw and _smoothed, <name>_outer_radius_change_cm and
  /// <name>_lumen_area_fraction of its ring) atomically, renames rings.part.csv to rings.csv,
  /// and sets results, definitions, the energy figures of contact and the files in `summary`.
  void finish(const std::filesystem::path& out, Summary& summary);

  /// The scalars finish() reports under results (tests).
  std::map<std::string, double> results() const;

 private:
  struct RingRef {
    double area = 0, outer_radius = 0, wall = 0;
    std::array<double, 3> centre{};
  };
  const TetMesh& mesh_;
  UreterOutputOptions options_;
  std::vector<RingRef> ref_;
  std::vector<double> node_arc_;
  std::vector<double> probe_arc_, probe_half_band_;
  std::vector<int> probe_ring_;
  int observe_node_ = -1;
  std::vector<int> observe_elements_;

  std::vector<RingSample> last_rings_;
  std::vector<double> last_probe_;
  bool any_contact_ = false;
  // Time series kept for smoothing and the probes file.
  std::vector<double> times_;
  std::vector<std::vector<double>> probe_mmhg_, probe_radius_change_, probe_fraction_;
  // Extremes over rings and samples.
  double max_drift_ = 0, min_fraction_ = 0, max_inward_ = 0, max_reduction_ = 0;
  double min_gap_ = 0, contact_energy_ = 0;
  int max_closed_ = 0;
  double observe_vm_ = 0, observe_vm_peak_ = 0;
  long samples_ = 0;
  std::filesystem::path out_;
  std::optional<CsvWriter> rings_csv_, probes_csv_;
};

/// Draws the probe pressures (tools/plot_pressure.py under /usr/bin/python3 with matplotlib):
/// <out>/pressure_vs_time.png and <out>/probe_ring_vs_time.png. Returns the PNGs written; a
/// missing Python, matplotlib or script is a warning in the log, never an error.
std::vector<std::string> plot_probes(const std::filesystem::path& out);

}  // namespace urosim::solid
