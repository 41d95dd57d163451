#pragma once
/// Boundary conditions of the fluid box, per face and per region of a face (thesis 2.2.5): a
/// disc or polygon on a face (the lumen opening) can carry its own condition while the rest of
/// the face carries another.
///
/// How each acts on the staggered grid (the ghost cells beyond the face; h the spacing):
/// - no_slip: the normal velocity on the face is zero; a tangential component's ghost is
///   2 u_wall - u_inside, so the average on the face is the wall's velocity. This places the
///   wall exactly on the face; the near-wall stencil is first order locally but the solution is
///   second order: for plane Poiseuille the discrete profile is the exact parabola plus
///   G h^2 / (8 mu) everywhere (a relative error (h / H)^2 at the centre).
/// - free_slip: zero normal velocity, tangential ghost = inside (zero shear).
/// - velocity: the normal component given on the face (uniform or parabolic: the value is the
///   maximum), tangential ghosts as for a wall moving with the given tangential velocity.
/// - pressure (inlet or outlet alike): p fixed on the face (pressure ghost 2 p_b - p_inside),
///   every velocity component of zero normal gradient (ghost = inside); the normal velocity on
///   the face is an unknown of the momentum equation.
/// - periodic: both faces of a direction, no ghosts of ours (the decomposition wraps them).
/// A region's condition applies to the boundary cells whose face centre lies inside it; a
/// tangential component between two cells of different conditions takes its lower cell's.
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/scene.hpp"
#include "fluid/cell_field.hpp"
#include "fluid/grid.hpp"
#include "fluid/stencil_problem.hpp"

namespace urosim::fluid {

enum class BcType { kPeriodic, kNoSlip, kFreeSlip, kVelocity, kPressure };

/// A part of a face in its two tangential coordinates (a, b): directions (y, z) on an x face,
/// (x, z) on a y face, (x, y) on a z face.
struct Region {
  enum class Shape { kWhole, kDisc, kPolygon, kLumen };
  Shape shape = Shape::kWhole;
  std::array<double, 2> centre{};
  double radius = 0;
  std::vector<std::array<double, 2>> polygon;
  /// kLumen (`region: lumen`): the opening of a rigid wall's lumen on the face, set once the
  /// walls are read (resolve_lumen_regions); takes the face's two tangential coordinates.
  std::function<bool(double, double)> lumen;
  std::string path;  ///< where the scene gave it (for messages)
  bool contains(double a, double b) const;
};

struct BoundaryEntry {
  Region region;
  BcType type = BcType::kFreeSlip;
  double pressure = 0;               ///< Ba, for kPressure
  std::array<double, 3> velocity{};  ///< cm/s: the wall's (kNoSlip) or the inflow's (kVelocity)
  bool parabolic = false;            ///< kVelocity: the normal component's profile
};

/// The two tangential directions of face direction d, in ascending order.
inline std::array<int, 2> tangential(int d) {
  return d == 0   ? std::array<int, 2>{1, 2}
         : d == 1 ? std::array<int, 2>{0, 2}
                  : std::array<int, 2>{0, 1};
}

class BoundaryConditions {
 public:
  /// `faces[f]`: the entries of face f (x_lo, x_hi, y_lo, y_hi, z_lo, z_hi), regions first, the
  /// last one the rest of the face. Periodic faces come in pairs (checked by the reader).
  BoundaryConditions(const Grid& grid, std::array<std::vector<BoundaryEntry>, 6> faces);

  /// The entry that applies at tangential cell (a, b) of face f (indices clamped to the face).
  const BoundaryEntry& at(int f, int a, int b) const;
  /// Whether any part of face f is of `type`.
  bool has(int f, BcType type) const;
  bool has(BcType type) const;

  /// Sets the normal velocity on the boundary faces of this rank's patches where it is given:
  /// walls and inflows on the grid's faces, zero on faces to removed blocks (free slip).
  void set_fixed(std::array<PatchField, 3>& u, const Decomposition& dec) const;
  /// Fills the ghosts that no patch owns (after the exchange between patches): beyond the
  /// grid's faces by the face's condition, beyond removed blocks by free slip.
  void fill_ghosts(std::array<PatchField, 3>& u, const Decomposition& dec) const;
  /// Whether the normal velocity at boundary face f, tangential cell (a, b) is given.
  bool fixed(int f, int a, int b) const { return at(f, a, b).type != BcType::kPressure; }

  /// The pressure's ghost rule at face f next to cell (i, j, k): Dirichlet on pressure parts.
  GhostRule pressure_rule(int f, int i, int j, int k) const;
  /// Fills p's unowned ghosts (after the exchange): 2 p_b - p on pressure parts of the grid's
  /// faces, p elsewhere (walls, removed blocks); an increment has p_b = 0.
  void fill_pressure_ghosts(PatchField& p, const Decomposition& dec, bool increment = false) const;

  const Grid& grid() const { return grid_; }

 private:
  double normal_velocity(int f, const BoundaryEntry& e, int i, int j, int k) const;
  Grid grid_;
  std::array<std::vector<BoundaryEntry>, 6> faces_;
  std::array<std::vector<std::uint8_t>, 6> map_;  // entry per tangential cell, a fastest
};

/// Reads fluid.boundaries: a face key (x_lo ... z_hi) or `others`, each a word (periodic,
/// no_slip, free_slip), one entry ({pressure: 10 Ba}, {velocity: [..] cm/s, profile:
/// parabolic}, {no_slip: [..] cm/s}, {free_slip: true}) or a list of entries with regions
/// ({region: {disc: {centre: [x, y, z], radius: r}}}, {region: {polygon: [[x, y, z], ...]}} or
/// {region: lumen}) and the rest last, as the entries BoundaryConditions is built from; `region:
/// lumen` is left to resolve_lumen_regions. Sets grid.periodic from it.
/// @throws InputError naming the key: an unknown type, a region off its face, an unpaired
/// periodic face, a face left without a condition.
std::array<std::vector<BoundaryEntry>, 6> read_boundary_entries(const Node& node, Grid& grid);

/// Gives every `region: lumen` the opening, on its face, of the first of the lumens that meets
/// that face at some cell centre (a rigid wall's: a lumen in a fluid-only scene is at rest).
/// @throws InputError naming the entry when no lumen meets its face.
void resolve_lumen_regions(
    std::array<std::vector<BoundaryEntry>, 6>& faces, const Grid& grid,
    const std::vector<std::function<bool(const std::array<double, 3>&)>>& lumens);

}  // namespace urosim::fluid
