#pragma once
// Separable exact discrete solutions of the 7-point Laplacian, for the solver tests: on cell
// centres sin(2 pi m x / L) (periodic), cos(pi m x / L) (Neumann: ghost = inside) and
// sin(pi m x / L) (Dirichlet: ghost = -inside) are eigenfunctions of the 3-point second
// difference, with lambda = -(4 / h^2) sin^2(pi m h / L) (periodic) or sin^2(pi m h / (2 L)).
#include <cmath>

#include "fluid/stencil_problem.hpp"

namespace urosim::fluid::modes {

enum class Mode { kPeriodic, kNeumann, kDirichlet };

// One direction of a separable exact solution.
struct Axis {
  int cells;
  double length;
  Mode mode;
  int m;  // wave number
  double h() const { return length / cells; }
  double value(int i) const {
    const double x = (i + 0.5) * h();
    switch (mode) {
      case Mode::kPeriodic:
        return std::sin(2 * M_PI * m * x / length);
      case Mode::kNeumann:
        return std::cos(M_PI * m * x / length);
      case Mode::kDirichlet:
        return std::sin(M_PI * m * x / length);
    }
    return 0;
  }
  double lambda() const {
    const double s = mode == Mode::kPeriodic ? std::sin(M_PI * m * h() / length)
                                             : std::sin(M_PI * m * h() / (2 * length));
    return -4.0 / (h() * h()) * s * s;
  }
  GhostRule rule() const {
    return mode == Mode::kDirichlet ? GhostRule::kDirichlet : GhostRule::kNeumann;
  }
};

}  // namespace urosim::fluid::modes
