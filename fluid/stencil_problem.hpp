#pragma once
/// The linear systems of the fluid step, as hypre's solvers receive them: (alpha - Lap_h) x = b
/// with the 7-point Laplacian of spacings dx, dy, dz on an index box. The pressure Poisson
/// equation (thesis Eqs 2.39-2.40) is alpha = 0 on the cells; a Crank-Nicolson viscous solve is
/// alpha = 2 / (nu dt) on the faces of one velocity component. One description, so the Struct
/// and the IJ back ends build the same matrix.
///
/// At a non-periodic face of the extent, the value beyond the last row (the ghost) is either
/// the row's own value (Neumann: zero normal gradient) or 2 g - the row's value (Dirichlet with g
/// on the face, second order there); g enters through b, which the caller assembles. A fixed row
/// (a boundary velocity) keeps the value b gives it: its couplings are removed both ways, so the
/// matrix stays symmetric, and the caller moves c * value into its neighbours' b.
#include <mpi.h>
#include <array>

#include <functional>
#include <vector>

#include "fluid/box.hpp"

namespace urosim::fluid {

enum class GhostRule { kNeumann, kDirichlet };

struct StencilProblem {
  Box extent;  ///< the global index space
  std::array<double, 3> spacing{1, 1, 1};
  double shift = 0;  ///< alpha
  /// The ghost rule at face f (x_lo, x_hi, y_lo, ...) for the row (i, j, k) next to it.
  std::function<GhostRule(int f, int i, int j, int k)> ghost;
  /// Rows held at their value; empty: none.
  std::function<bool(int i, int j, int k)> fixed;
  /// Rows of the system (a reduced domain's); empty: every row of the extent. A missing
  /// neighbour inside the extent (a removed block) is a zero-gradient (Neumann) ghost.
  std::function<bool(int i, int j, int k)> exists;
};

/// The condition number bound (alpha + 4 sum_d 1/h_d^2) / alpha of the shifted system: below
/// about 10 a diagonally preconditioned CG needs a handful of cheap iterations, fewer seconds
/// than a multigrid cycle's (a Crank-Nicolson step at a convective time step).
inline double shifted_condition(const StencilProblem& p) {
  double sum = 0;
  for (int d = 0; d < 3; ++d)
    sum += 1.0 / (p.spacing[d] * p.spacing[d]);
  return p.shift > 0 ? (p.shift + 4 * sum) / p.shift : 1e300;
}
constexpr double kDiagonalEnough = 10.0;

/// The coupling 1 / h^2 of direction d.
inline double coupling(const StencilProblem& p, int d) {
  return 1.0 / (p.spacing[d] * p.spacing[d]);
}

}  // namespace urosim::fluid

namespace urosim::fluid {

/// One row of the matrix: the diagonal, then the couplings to -x, +x, -y, +y, -z, +z (zero
/// where the neighbour is beyond a non-periodic face or fixed). Both back ends assemble from it.
struct StencilRow {
  double diagonal = 0;
  std::array<double, 6> off{};
};
StencilRow stencil_row(const StencilProblem& p, const std::array<bool, 3>& periodic, int i, int j,
                       int k);

/// Checks, on every rank together, that the ranks' rows are the system's: each box inside the
/// extent and, over all ranks, as many rows as the extent has existing ones (a missing row
/// would silently become a fixed zero, or a wrong column).
/// @throws InputError on every rank otherwise.
void check_rows(const StencilProblem& p, const std::vector<Box>& local, MPI_Comm comm);

/// Whether the matrix has constants in its null space (no shift, Dirichlet ghost or fixed row).
/// Collective over comm (the rows are spread over its ranks).
bool is_singular(const StencilProblem& p, const std::array<bool, 3>& periodic,
                 const std::vector<Box>& local, MPI_Comm comm);

}  // namespace urosim::fluid
