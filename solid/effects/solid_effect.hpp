#pragma once
/// A physical effect on the wall (LAMMPS fix / OpenFOAM fvModel style): a scene turns it on by
/// name, it parses its own keys, and it declares the hooks it uses. An effect the scene does not
/// name is never constructed.
#include <limits>
#include <map>
#include <memory>
#include <span>
#include <string>

#include "common/scene.hpp"
#include "solid/solid_model.hpp"
#include "solid/solid_state.hpp"

namespace urosim::solid {

/// The hooks of one step, in the order the integrator calls them.
enum Hook : unsigned {
  kExternalForce = 1u << 0,  ///< add_forces: loads (pressures, gravity, contraction, ...)
  kConstraint = 1u << 1,     ///< constrain: fixed or prescribed degrees of freedom
};

class SolidEffect {
 public:
  virtual ~SolidEffect() = default;
  /// The scene's name of the effect ("external_pressure"), and the label in summary.yaml.
  virtual std::string label() const = 0;
  virtual unsigned hooks() const = 0;

  /// Adds this effect's external force at time t, scaled by `load_factor` (the quasi-static
  /// ramp; 1 in dynamic runs), to f (3 per node, dyn).
  /// Not const: an effect may keep per-step figures (contact pressures) for its diagnostics.
  virtual void add_forces(const SolidState& /*state*/, double /*t*/, double /*load_factor*/,
                          std::span<double> /*f*/) {}
  /// Zeroes the constrained components of a per-node vector (forces, free-dof masks).
  virtual void constrain(std::span<double> /*per_node*/) const {}
  /// Imposes the constrained components of positions and velocities at time t.
  virtual void impose(std::span<double> /*x*/, std::span<double> /*v*/, double /*t*/) const {}
  /// The longest explicit step this effect allows (s): a stiff effect (a contact penalty) adds
  /// its own limit to the wall's; the run takes the smallest. Infinite for most effects.
  virtual double stable_time_step() const { return std::numeric_limits<double>::infinity(); }
  /// Scalars for summary.yaml's `results` (named by the effect, CGS unless the name says
  /// otherwise), after the run.
  virtual void results(std::map<std::string, double>& /*out*/) const {}
};

}  // namespace urosim::solid
