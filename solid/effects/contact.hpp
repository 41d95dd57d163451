#pragma once
/// Description: self-contact of the lumen when the wall closes (thesis 2.3: Y-code's penalty
/// contact after Munjiza-NBS detection; 5.5.2: the contact pressure of a closed ureter). A
/// node-to-surface penalty on one face set, symmetric by construction: every node of the surface is
/// tested against every face of it that is not its own or a neighbour's (faces sharing a node with
/// the node's surface neighbours: contact at element scale is a fold, not a closure).
///
/// Each step a node looks at the faces (contact_search.hpp: binned, Verlet lists) whose plane it
/// lies within (-max_depth, offset + max_depth) of, d being the signed distance along the face's
/// current unit normal (positive on the lumen side), whose triangle holds its foot point
/// (barycentrics >= -0.02) and that face it: n_node . n_face < facing (n_node: the area-weighted
/// mean normal of its surface faces, current configuration). Of these it takes the closest (the
/// smallest |d|: the closest-point projection; across an edge of the other side it would otherwise
/// be pushed twice), and is in contact when that d < offset: penetrated, or within the offset.
/// Deeper than max_depth it is let go: the face would be one behind the wall it should have met.
///
/// Force: a pair with depth delta = offset - d > 0 pushes the node with F = (k_n / 2) delta A_node
/// along +n_face (A_node: a third of the reference areas of its surface faces) and the face's nodes
/// with -F split by the barycentrics, so linear momentum is conserved exactly. Each pass of the
/// symmetric pair (A's nodes into B's faces, B's into A's) carries half the penalty, so two walls
/// pressed together by delta carry the traction k_n delta: k_n is the contact pressure per cm of
/// penetration. The load ramp (load_factor) does not scale it: contact is a constraint, not a load.
/// Forces are gathered serially in node order: any thread count gives the same bits.
///
/// Penalty: `penalty: auto` (default) takes the stiffest k_n whose spring costs the undamped wall a
/// quarter of its explicit step: omega_c^2 = omega_w^2 (1 / 0.75^2 - 1), omega_w = 2 c_p / h_min
/// (the wall's P-wave limit, h_min its smallest altitude), omega_c^2 = 2 k_n max(A_node / m_node)
/// (stable_time_step), both at the material's density: mass scaling lifts the spring's step, not
/// its stiffness. It adapts to the mesh: where the smallest element lies inside the wall and
/// the lumen nodes are heavy (the Mesh 4 ureter: one element through the wall) k_n comes out at
/// 11 E_max / h_min, on finer tubes 2-6. A number is a factor on k_ref = E_max / h_min (Ba/cm),
/// E_max = 2 (1 + nu) x the largest shear modulus the wall can use (the table's maximum: the
/// modulus the wall's own step assumes, so the step cost of a given factor does not depend on the
/// material). A `stiffness` in Ba/cm is not offered: the unit system has no pressure-per-length
/// dimension. The penetration is p / k_n: with auto on the Mesh 4 ureter, 50 kPa sinks 5e-5 cm into
/// the Fung wall (E_max 8.3 MPa; 0.03% of its 0.17 cm) and 8e-3 cm (4.6%) into the linear 5 kPa
/// wall, whose own strain at 50 kPa would be 10; the thesis's 20 mmHg sinks 4e-4 cm into the linear
/// wall.
///
/// Usage:
///   - contact: {}                                   # face set "lumen", penalty auto
///   - contact: {surface: inner, penalty: 2, offset: 0 cm, max_depth: 0.01 cm, facing: -0.3}
///   surface: the face set (default lumen; the generated tube's is "inner").
///   penalty: auto or a factor on E_max / h_min (> 0).
///   modulus: E_max, the stiffest Young's modulus the wall uses (default: the material's, for a
///   table its last row); a modulus table that the run never climbs to its end names it here
///   so that the penalty and its time step follow the strains the run reaches.
///   offset: contact engages this far before touching (default 0 cm, >= 0).
///   damping: normal contact damping, a fraction of each pair's critical damping (default 0, in
///   [0, 1); LS-DYNA's VDC): F = max(0, k delta A - c v_n), v_n the node's normal velocity
///   relative to the face, c = damping x 2 sqrt((k_n / 2) A_i m_i / 2). It damps the chatter of
///   a penalty spring struck by a closing wall and never holds surfaces together; it removes
///   energy only while surfaces move against each other, and the step shrinks by
///   sqrt(1 + damping^2) - damping.
///   max_depth: default half the thinnest element layer under the surface (the smallest height of
///   a surface face's tetrahedron over it: a wall is at least that thick, so a lumen face beyond
///   the wall is never within reach), at most twice the smallest altitude h_min (deeper means the
///   penalty has failed: with auto, a contact pressure above ~2.5 E_max on the worst mesh; a
///   larger reach only widens the search).
///   facing: the largest n_node . n_face of a pair (default -0.3, normals more than 107 degrees
///   apart): closing walls meet nearly antiparallel (< -0.7), neighbours on a smooth or bent
///   surface stay near +1, and a sharp ridge of the wall is excluded topologically.
#include <array>
#include <optional>
#include <vector>

#include "solid/effects/contact_search.hpp"
#include "solid/effects/solid_effect.hpp"

namespace urosim::solid {

class Contact final : public SolidEffect {
 public:
  Contact(const Node& node, const SolidModel& model);
  std::string label() const override { return "contact"; }
  unsigned hooks() const override { return kExternalForce; }
  void add_forces(const SolidState& state, double t, double load_factor,
                  std::span<double> f) override;
  /// The step of wall and contact together (s): omega^2 = omega_wall^2 + omega_contact^2 (the
  /// largest eigenvalue of a sum of stiffnesses is at most the sum of theirs), omega_wall = 2 /
  /// the wall's own limit, omega_contact^2 = 4 (k_n / 2) A_node / m_node (Gershgorin on a node that
  /// is both a penetrating node and a vertex of faces the other side's nodes press on; largest
  /// over the surface nodes). The driver's min with the wall's limit then returns this value.
  double stable_time_step() const override;
  /// contact_max_pressure_Ba, contact_min_signed_gap_cm (min over the run; .inf when no node ever
  /// faced a face within reach), contact_pairs_max, contact_penalty_Ba_per_cm.
  void results(std::map<std::string, double>& out) const override;

  // Figures of the last add_forces, for diagnostics (probes, fields, the energy balance).

  /// The surface's triangles (global node indices, normals out of the solid into the lumen).
  std::span<const std::array<int, 3>> faces() const { return faces_; }
  /// The surface's nodes (global indices, increasing); per-node arrays follow this order.
  std::span<const int> nodes() const { return nodes_; }
  /// Per face: the normal contact force on it (dyn): each node's contact force magnitude shared to
  /// its faces by current area, so face_force / face_area is the contact pressure and the sum
  /// over faces is total_force().
  std::span<const double> face_force() const { return face_force_; }
  /// Per face: current area (cm^2).
  std::span<const double> face_area() const { return face_area_; }
  /// Per node: contact pressure (Ba), |contact force on the node| / its current tributary area.
  std::span<const double> node_pressure() const { return node_pressure_; }
  /// Per node: signed distance d (cm) to the face it selected (.inf when none within reach).
  std::span<const double> node_gap() const { return node_gap_; }
  /// Per node: the face (index into faces()) it selected, -1 when none.
  std::span<const int> node_face() const { return node_face_; }
  /// Sum over all surface nodes of |contact force| (dyn): both sides of a contact are counted,
  /// i.e. for two walls pressed together twice the force either exerts on the other.
  double total_force() const { return total_force_; }
  /// Sum of the pairs' forces F = (k_n / 2) delta A_node (dyn), each pair once: for two walls
  /// pressed together the force either exerts on the other (total_force() / 2 when the normals are
  /// opposite).
  double pair_force() const { return pair_force_; }
  /// The most negative signed distance of the step (cm): the smallest node_gap(), i.e. of each
  /// node's selected face (its closest facing face within reach); .inf when no node has one.
  double min_signed_gap() const { return min_gap_; }
  /// The penalty potential, sum over pairs of 1/2 (k_n / 2) delta^2 A_node (erg).
  double contact_energy() const { return energy_; }
  /// Nodes in contact (delta > 0) this step.
  int num_pairs() const { return pairs_; }

  double penalty_stiffness() const { return k_n_; }  ///< k_n (Ba/cm)
  double max_depth() const { return max_depth_; }    ///< cm
  double offset() const { return offset_; }          ///< cm
  double facing() const { return facing_; }
  /// The contact spring's own limit 2 / omega_contact (s), without the wall: ~ 1 / sqrt(penalty).
  double penalty_time_step() const { return dt_contact_; }
  const ContactSearch& search() const { return *search_; }

 private:
  void select_faces();

  // Surface: global ids and the local (0..n-1) topology the loops use.
  std::vector<std::array<int, 3>> faces_, local_faces_;
  std::vector<int> nodes_;
  std::vector<int> node_face_start_, node_faces_;  // CSR: node -> incident faces
  std::vector<double> ref_node_area_;              // cm^2
  double k_n_ = 0, offset_ = 0, max_depth_ = 0, facing_ = -0.3, damping_ = 0;
  std::vector<double> pair_damping_;  // per surface node (dyn s/cm), with damping > 0
  double dt_wall_ = 0, dt_contact_ = 0;
  std::optional<ContactSearch> search_;  // built once the surface is known

  // Per-step work arrays (sized once).
  std::vector<double> xs_, face_normal_, frame_, node_normal_, node_area_, fc_;
  std::vector<std::array<double, 3>> node_w_;
  // Outputs.
  std::vector<double> face_force_, face_area_, node_pressure_, node_gap_;
  std::vector<int> node_face_;
  double total_force_ = 0, pair_force_ = 0, min_gap_ = 0, energy_ = 0;
  int pairs_ = 0;
  bool had_pairs_ = true;  // the last step had a pair (or is the first): outputs to clear
  // Over the run.
  double max_pressure_run_ = 0, min_gap_run_ = 0;
  int pairs_max_run_ = 0;
};

}  // namespace urosim::solid
