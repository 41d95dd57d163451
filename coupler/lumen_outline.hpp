#pragma once
/// The solid's lumen as the fluid needs it before it lays out its grid (ARCHITECTURE.md,
/// protocol 1): the lumen's node grid at t_0 (rings along the line, columns around), whose end
/// rings are the openings on the fluid's inlet and outlet faces (`region: lumen`), and the IB
/// points at t_0, which the fluid checks it can hold and keeps its blocks around. Sent once, by
/// the solid's leader to every fluid rank, after the fluid said which spacing it wants.
#include <array>
#include <string>
#include <vector>

#include "coupler/partner.hpp"

namespace urosim::coupler {

struct LumenOutline {
  int rings = 0;               ///< cross-sections along the lumen (first and last: its ends)
  int columns = 0;             ///< nodes around each ring, in order around (the grid is periodic)
  std::vector<double> x;       ///< node (r, j) at 3 (r columns + j), cm
  std::vector<double> points;  ///< the IB points at t_0, 3 per point (cm)
  std::vector<double> arc;     ///< each ring's arc length along the solid's centre line (cm)
  /// The solid's travelling contractions, by name: LumenState::fronts follows this order.
  std::vector<std::string> contractions;

  std::array<double, 3> node(int r, int j) const {
    const std::size_t n = 3 * (static_cast<std::size_t>(r) * columns + j);
    return {x[n], x[n + 1], x[n + 2]};
  }
};

/// What the fluid asks of the solid's points (the first message after the handshake).
struct WallRequest {
  std::array<double, 3> spacing{};  ///< the fluid's cell sizes (cm): the points' spacing follows
  double wall_offset = 0;           ///< cm into the wall (the forcing's retraction)
  /// The fluid measures the lumen (diagnostics: [lumen_flow]): the solid sends a LumenState
  /// with every window's points. Otherwise nothing of it is made or sent.
  bool lumen_each_window = false;
};

/// The lumen as the solid has it at the end of the window whose points go with it: the node
/// grid (as LumenOutline::x) and each contraction's front (cm of arc length; NaN before it
/// starts).
struct LumenState {
  std::vector<double> x;
  std::vector<double> fronts;
};

/// Fluid side, collective over both programs (the fluid's leader sends).
void send_request(const Partner& partner, const WallRequest& request);
/// Solid side, collective: on every solid rank.
WallRequest receive_request(const Partner& partner);
/// Solid side, collective (the solid's leader sends). @throws InputError for a grid whose sizes
/// do not match (x.size() != 3 rings columns) or with fewer than 2 rings or 3 columns.
void send_outline(const Partner& partner, const LumenOutline& outline);
/// Fluid side, collective: on every fluid rank.
LumenOutline receive_outline(const Partner& partner);
/// Solid side, collective (the solid's leader sends), after a window's points.
void send_lumen_state(const Partner& partner, const LumenState& state);
/// Fluid side, collective: on every fluid rank.
LumenState receive_lumen_state(const Partner& partner);

}  // namespace urosim::coupler
