#pragma once
/// The scene's `coupling:` block (ARCHITECTURE.md, the coupler's protocol): the scheme, its
/// window's substeps, and what each scheme alone takes. A key another scheme takes is refused.
#include <optional>

#include "common/scene.hpp"

namespace urosim::coupler {

enum class Scheme { kExplicit, kImplicit };
/// The implicit window's fixed-point acceleration: Aitken's one dynamic factor, or interface
/// quasi-Newton (IQN-ILS) with columns reused from past windows.
enum class Acceleration { kAitken, kQuasiNewton };

struct CouplingOptions {
  Scheme scheme = Scheme::kImplicit;
  std::optional<long> substeps;  ///< solid steps a fluid step; nullopt: auto
  int extrapolation = 0;         ///< explicit: 0 holds the last force, 1 extrapolates the last two
  /// implicit: max |G(X~) - X~| over the largest displacement since t_0 (at least a thousandth
  /// of a fluid cell): the fluid's own solves leave about 1e-3 (the coupled tube, README)
  double tolerance = 1e-3;
  long max_iterations = 50;  ///< implicit: iterations a window
  double relaxation = 0.5;   ///< implicit: the factor of a step with no model (a window's first)
  Acceleration acceleration = Acceleration::kQuasiNewton;  ///< implicit
  int reuse = 0;  ///< implicit, iqn_ils: past windows whose columns stay in the model
  /// explicit: the fluid's condition at the wall: 0 the wall's velocity (Dirichlet); r > 0 Robin:
  /// the velocity gives way by dt / (r m) times the force's change, m the wall's mass at the
  /// point (Fernandez, Mullaert, Vidrascu 2013's explicit Robin-Neumann coefficient at r = 1).
  double robin = 0;
};

/// Reads `coupling` from the scene root (absent: the defaults).
/// @throws InputError naming the key and what it accepts.
CouplingOptions read_coupling(const Node& root);

}  // namespace urosim::coupler
