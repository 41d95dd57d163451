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
  double external_work = 0;   ///< work of the external forces so far (erg)
  double damping_work = 0;    ///< energy removed by the mass-proportional damping (erg)

  bool operator==(const SolidState&) const = default;
};

}  // namespace urosim::solid
