#pragma once
/// The solid's side of the coupled run (issue 6; ARCHITECTURE.md, protocol 2): window by window,
/// N substeps under the fluid's force as the scheme states it, then the lumen's IB points at
/// t_n+1 to the coupler; under the implicit scheme the window runs again from its saved state
/// (SolidState is the whole state, substeps included) until the coupler accepts it. Conservation
/// is checked as it goes: at each substep the lumen nodes carry the points' total force, and
/// over each window the kicks deliver the stated history's impulse.
#include <array>
#include <functional>
#include <span>
#include <vector>

#include "common/geometry/ib_points.hpp"
#include "common/summary.hpp"
#include "coupler/solid_participant.hpp"
#include "solid/effects/fluid_load.hpp"
#include "solid/solid_solver.hpp"

namespace urosim::solid {

/// The IB points' positions (3 per point, cm) for nodal positions `x` (3 per mesh node), or their
/// velocities for nodal velocities: each point's weights over its lumen-grid nodes,
/// `lumen_nodes` mapping those to mesh nodes.
std::vector<double> point_positions(const geometry::IbPointSet& points,
                                    const std::vector<int>& lumen_nodes,
                                    const std::vector<double>& x);

/// The wall's mass at each IB point (g) for the Robin coupling: 1 / m_p = sum_k w_pk c_k A_k /
/// a_p over its nodes k, c_k = the node's free fraction of dofs over its lumped mass, A_k the
/// points' area on the node (sum_p w_pk a_p), a_p the point's: on a uniform free wall the
/// nodes' masses shared by area; infinite where the wall is held (the plain condition there).
std::vector<double> point_masses(const geometry::IbPointSet& points,
                                 const std::vector<int>& lumen_nodes, std::span<const double> mass,
                                 std::span<const unsigned char> free);

/// Point p's parent quad's normal from its diagonals (corners (r, j), (r + 1, j), (r + 1, j + 1),
/// (r, j + 1)) in nodal positions x, unnormalised; its sign is the grid's, not the wall's.
std::array<double, 3> quad_normal(const geometry::IbPointSet& points,
                                  const std::vector<int>& lumen_nodes, long p,
                                  const std::vector<double>& x);

/// The lumen's IB points as the fluid holds them: interpolated from the lumen nodes, then moved
/// `offset` along the wall's normal into the wall (the fluid's retraction: the kernel's effective
/// no-slip wall lies inside the fluid from its points, so retracted points put it on the solid's
/// surface). The normal is each point's parent quad's, from its diagonals, in the current shape.
class LumenPoints {
 public:
  /// `columns`: the lumen grid's nodes per ring; `lumen_nodes` as for point_positions.
  LumenPoints(const geometry::IbPointSet& points, std::vector<int> lumen_nodes, int columns,
              const std::vector<double>& x_ref, double offset);
  std::vector<double> positions(const std::vector<double>& x) const;  ///< 3 per point (cm)
  const std::vector<int>& lumen_nodes() const { return lumen_nodes_; }

 private:
  const geometry::IbPointSet& points_;
  std::vector<int> lumen_nodes_;
  double offset_;
  std::vector<signed char> outward_;  // +1 where the quad's diagonal normal points into the wall
};

struct CoupledMarchFigures {
  double substep_mismatch = 0;  ///< max |node total - point total| / |point total|, substeps
  double impulse_mismatch = 0;  ///< max |kicks' impulse - history's| / |history's|, windows
  long substeps = 0;            ///< solid steps taken in accepted windows (repeats not counted)
  double substep_seconds = 0;   ///< wall time in the substeps, repeats included
  double exchange_seconds = 0;  ///< wall time in advance(): the exchanges and the fluid's step
};

/// Marches `solver` (whose effects hold `load`) to `end_time` in the clock's windows; `record`
/// after each accepted window. `ramp` (s, 0: none) scales every load as in a dynamic run.
/// `lumen_state` (nodal positions, time at the window's end) gives what goes with each window's
/// points when the fluid measures the lumen (participant.wants_lumen()).
CoupledMarchFigures march_coupled(
    SolidSolver& solver, FluidLoad& load, const geometry::IbPointSet& points,
    const LumenPoints& lumen, coupler::SolidParticipant& participant,
    const coupler::CouplingClock& clock, double end_time, double ramp,
    const std::function<void(const SolidSolver&)>& record,
    const std::function<coupler::LumenState(const std::vector<double>&, double)>& lumen_state);

/// The coupling's figures for summary.yaml: `coupling` (scheme, substeps, windows, iterations)
/// and `conservation`.
void report_coupling(const coupler::CouplingOptions& options, const coupler::CouplingClock& clock,
                     const coupler::WindowStats& stats, const CoupledMarchFigures& figures,
                     Summary& summary);

}  // namespace urosim::solid
