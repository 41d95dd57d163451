#pragma once
/// The immersed boundary's verification diagnostics (`diagnostics: [ib_pipe_poiseuille]`), each
/// against its exact or published value computed from the scene's own parameters
/// (validation.md), and the forcing loop's figures for summary.yaml.
/// - ib_pipe_poiseuille: a rigid tube with a lumen force G along its axis; the lumen's flow rate
///   against Hagen-Poiseuille, pi G R^4 / (8 mu): flow_rate_relative_error, and wall_slip (max
///   |I(u) - V| at the points over the lumen's mean speed), and the mean wall shear stress
///   against G R / 2, the force balance of the lumen (wall_shear_stress_relative_error).
/// - ib_square_duct: the same in a rigid square duct against the series (White Eq 3-48), its
///   mean shear stress against G s / 4.
/// - peristaltic_pumping: a prescribed peristaltic wave (tube or channel) with its pressure rise;
///   the lumen's flow averaged over the run's last period, normalised (pi a^2 c for the tube,
///   2 a c per unit depth for the channel): mean_flow_normalised, mean_flow_theory (Shapiro,
///   Jaffrin & Weinberg's long-wavelength Stokes value), mean_flow_error (their difference, in
///   the normalised unit) and mean_flow_relative_error.
/// - schafer_turek: a rigid cylinder across a channel (benchmark 2D-1, one periodic direction);
///   drag_coefficient and lift_coefficient from the wall's force per unit depth and the inflow's
///   mean speed, against 5.5795 and 0.0106; pressure_difference, front minus back: the cell
///   pressures on the axis at least 2h outside the surface, extrapolated linearly to it, against
///   0.1175.
/// - sphere_drag: a rigid sphere in a stream along x; drag_coefficient F_x / (rho U^2 / 2 pi d^2
///   / 4) with U the inlet face's mean speed, against the standard drag curve at the run's Re
///   (drag_coefficient_standard), and blockage_ratio, d over the box's narrowest side.
#include <string>

#include "common/summary.hpp"
#include "fluid/immersed_walls.hpp"

namespace urosim::fluid {

struct FluidSetup;

/// What the run measured for the diagnostics beyond the end state.
struct IbRunFigures {
  double mean_lumen_flow = 0;  ///< integral of wall 0's lumen flow over mean_window (cm3)
  double mean_window = 0;      ///< s: the last period, when wall 0 moves periodically
  double slip = 0;             ///< max |I(u) - V| at the end (cm/s)
};

/// The forcing loop per step, summed over the run.
class IbStatistics {
 public:
  void add(const IbStepResult& r);
  /// Into summary.yaml: resolution.ib_points and the immersed_boundary section.
  void report(const ImmersedWalls& walls, const FluidSetup& setup, Summary& summary) const;

 private:
  long steps_ = 0, iterations_ = 0, capped_ = 0, stalled_ = 0, pressure_iterations_ = 0;
  int iterations_max_ = 0;
  double slip_max_ = 0;
};

bool is_ib_verification(const std::string& name);
std::string ib_verification_names();

/// @throws InputError when the scene lacks the diagnostic's shape (naming what it needs).
void verify_ib(const std::string& name, const ImmersedWalls& walls, const NavierStokes& ns,
               const FluidSetup& setup, const IbRunFigures& figures, Summary& summary);

}  // namespace urosim::fluid
