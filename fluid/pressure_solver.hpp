#pragma once
/// The pressure Poisson equation of the projection (thesis Eqs 2.39-2.40), -Lap_h p = -rhs on the
/// cell centres of the staggered grid, solved by hypre (issue 4: no Krylov or multigrid code of our
/// own). This file holds the Struct-interface solver: PFMG-preconditioned CG on the 7-point
/// Laplacian of spacings dx, dy, dz.
///
/// Faces: periodic (from the decomposition), Neumann (zero normal gradient: walls and velocity
/// boundaries; the ghost equals the cell inside) or Dirichlet (p given on the face, zero here:
/// the projection's increment at a pressure inlet or outlet; the ghost is minus the cell inside,
/// second order at the face). Without a Dirichlet face the operator is singular (constants): the
/// right-hand side loses its mean first, so the system is consistent, and the solution's mean is
/// removed after, so it is unique.
#include <HYPRE_struct_ls.h>

#include <array>

#include "fluid/cell_field.hpp"
#include "fluid/decomposition.hpp"

namespace urosim::fluid {

enum class PressureFace { kNeumann, kDirichlet };

struct PressureSolverOptions {
  double tolerance = 1e-10;  ///< relative residual (2-norm) at which CG stops
  int max_iterations = 200;
};

class PressureSolver {
 public:
  /// `faces`: x_lo, x_hi, y_lo, y_hi, z_lo, z_hi (ignored where the decomposition is periodic).
  PressureSolver(const Decomposition& dec, std::array<double, 3> spacing,
                 std::array<PressureFace, 6> faces, PressureSolverOptions options = {});
  ~PressureSolver();
  PressureSolver(const PressureSolver&) = delete;
  PressureSolver& operator=(const PressureSolver&) = delete;

  struct Result {
    int iterations = 0;
    double relative_residual = 0;
  };
  /// Solves Lap_h p = rhs for p on this rank's box (interior cells; ghosts untouched), starting
  /// from p as given (a warm start). Collective.
  Result solve(const CellField& rhs, CellField& p);
  /// Whether the operator has constants in its null space (no Dirichlet face).
  bool singular() const { return singular_; }

 private:
  const Decomposition& dec_;
  bool singular_ = true;
  HYPRE_StructGrid grid_ = nullptr;
  HYPRE_StructStencil stencil_ = nullptr;
  HYPRE_StructMatrix a_ = nullptr;
  HYPRE_StructVector b_ = nullptr, x_ = nullptr;
  HYPRE_StructSolver pcg_ = nullptr, pfmg_ = nullptr;
};

}  // namespace urosim::fluid
