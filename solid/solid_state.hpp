#pragma once
/// The whole time-dependent state of the solid. Copying it is the checkpoint: restoring a copy
/// and stepping on reproduces the original run bit for bit (the coupler's implicit scheme repeats
/// windows from a saved state).
#include <vector>

namespace urosim::solid {

struct SolidState {
  double time = 0;  ///< s
  long step = 0;
  std::vector<double> x;      ///< current positions, 3 per node (cm)
  std::vector<double> v;      ///< velocities at the half step t - dt/2 (cm/s)
  std::vector<double> f_ext;  ///< external force of the last step, 3 per node (dyn)
  double mass_damping = 0;    ///< dynamic relaxation's mass-proportional coefficient (1/s)
  /// Work so far (erg) over the free degrees of freedom, each step's increment f . (v(t - dt/2) +
  /// v(t + dt/2)) / 2 dt: with it the central-difference update balances exactly (round-off),
  /// KE(t + dt/2) = injected_kinetic_energy + internal_work + external_work - damping_work.
  double external_work = 0;  ///< of the external forces (loads, contact)
  double internal_work = 0;  ///< of the wall's internal forces, its material damping included:
                             ///< negative, minus the strain energy stored and dissipated
  double damping_work = 0;   ///< removed by the mass-proportional damping (>= 0)
  double injected_kinetic_energy = 0;  ///< kinetic energy set from outside (set_velocities)

  bool operator==(const SolidState&) const = default;
};

}  // namespace urosim::solid
