#pragma once
/// The verification diagnostics a fluid scene can name (`diagnostics: [plane_poiseuille]`):
/// each compares the end state with the exact or published solution, computed from the scene's
/// own parameters (density, viscosity, boundary pressures, box), so a sweep over them is checked
/// too (validation.md).
/// - taylor_green: the decaying vortex; velocity_relative_error (max norm over U F(t)).
/// - plane_poiseuille: between no-slip plates, driven by the pressure faces;
///   velocity_relative_error (max norm over the centre velocity) and the error the wall
///   treatment predicts, predicted_relative_error = (h / H)^2 (boundary_conditions.hpp).
/// - square_duct: rectangular duct, series solution (White Eq 3-48); flow_rate_relative_error.
/// - ghia_cavity: lid-driven cavity against Ghia, Ghia & Shin 1982 at Re 100;
///   ghia_u_max_error, ghia_v_max_error (fractions of the lid speed).
#include <string>

#include "common/summary.hpp"
#include "fluid/navier_stokes.hpp"

namespace urosim::fluid {

struct FluidSetup;

bool is_verification(const std::string& name);
std::string verification_names();

/// Computes the named diagnostic's results into the summary. Collective.
/// @throws InputError when the scene does not have the diagnostic's shape (naming what is
/// missing: "plane_poiseuille needs pressure faces on both ends of one direction").
void verify(const std::string& name, const NavierStokes& ns, const FluidSetup& setup,
            Summary& summary);

/// The flow rate (cm3/s) through the face plane of direction d nearest `at`. Collective.
double flow_rate(const NavierStokes& ns, int d, double at);
/// The same over the faces whose centres lie within `radius` of `centre` in the plane (a lumen's
/// opening on a face: the flow into a coupled tube). Collective.
double flow_rate_within(const NavierStokes& ns, int d, double at,
                        const std::array<double, 3>& centre, double radius);

}  // namespace urosim::fluid
