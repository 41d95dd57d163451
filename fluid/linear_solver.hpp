#pragma once
/// hypre's solvers for the fluid's systems (issue 4: no Krylov or multigrid code of our own),
/// behind one small interface so the scene chooses: PFMG-preconditioned CG through the Struct
/// interface, or BoomerAMG-preconditioned CG through IJ/ParCSR.
///
/// A singular system (constants in the null space: the all-Neumann pressure) is made
/// consistent by removing b's mean before the solve and made unique by removing x's mean after.
#include <memory>
#include <string>
#include <vector>

#include "fluid/cell_field.hpp"
#include "fluid/decomposition.hpp"
#include "fluid/stencil_problem.hpp"

namespace urosim::fluid {

struct SolverOptions {
  double tolerance = 1e-10;  ///< relative residual (2-norm) at which CG stops
  int max_iterations = 200;
  /// PFMG's smoothing sweeps before and after each coarse correction: more sweeps, fewer
  /// iterations; 2 pays on a developing flow from rest, 1 on a smooth, nearly steady one.
  int relax_sweeps = 1;
};

struct SolveResult {
  int iterations = 0;
  double relative_residual = 0;
};

/// A CG that stops short of its cap, with hypre's no-convergence flag and a residual of 0 (or
/// none), broke down (an indefinite preconditioner: PFMG's red-black sweeps coarsened past a
/// reduced domain's blocks, after one iteration): its answer is not a solution. hypre also flags
/// a solve that met its tolerance but not a stricter recheck; that one has a residual and is kept.
/// @throws RunError naming the solver key.
void check_breakdown(bool flagged, const SolveResult& r, int cap);

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  /// Solves (alpha - Lap_h) x = b on this rank's patches (interior rows), starting from x as
  /// given (a warm start). x's ghosts come back undefined (hypre may work in them): refill
  /// them. b is scratch: a singular system's loses its mean. Collective.
  virtual SolveResult solve(PatchField& b, PatchField& x) = 0;
  /// solve() stopped after at most `max_iterations` whatever the residual (the immersed
  /// boundary's inner pass, as the thesis takes it).
  virtual SolveResult solve_capped(PatchField& b, PatchField& x, int max_iterations) = 0;
  virtual bool singular() const = 0;
};

enum class SolverMethod { kPfmgPcg, kBoomerAmgPcg };

/// The names the scene uses (fluid.pressure_solver.method): pfmg_pcg, boomeramg_pcg.
SolverMethod solver_method(const std::string& name);
const std::vector<std::string>& solver_method_names();

/// `local`: this rank's rows, as boxes inside problem.extent (one per patch: the patches of the
/// field's centring); the decomposition gives the communicator and the periodic directions.
/// @throws InputError naming fluid.pressure_solver.* for a tolerance outside (0, 1) or a
/// non-positive iteration cap.
std::unique_ptr<LinearSolver> make_linear_solver(SolverMethod method, const Decomposition& dec,
                                                 const std::vector<Box>& local,
                                                 StencilProblem problem,
                                                 SolverOptions options = {});

/// Removes the global mean of v (the values of this rank's rows, over all ranks). Collective.
void remove_mean(std::vector<double>& v, MPI_Comm comm);

}  // namespace urosim::fluid
