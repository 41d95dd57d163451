#pragma once
/// BoomerAMG-preconditioned CG through hypre's IJ/ParCSR interface. Algebraic multigrid sees the
/// matrix, not the grid: it coarsens along the strong couplings wherever they are (rows whose
/// ghost rule changes along a face, fixed rows, thin periodic directions), and it cross-checks
/// PFMG. The same StencilProblem as StructPcgSolver, assembled row by row from stencil_row.
/// BoomerAMG: Henson and Yang, Appl. Numer. Math. 41 (2002) 155-177. HMIS coarsening: De Sterck,
/// Yang and Heys, SIAM J. Matrix Anal. Appl. 27 (2006) 1019-1039. Extended+i interpolation: De
/// Sterck, Falgout, Nolting and Yang, Numer. Linear Algebra Appl. 15 (2008) 115-139.
#include <HYPRE.h>  // HYPRE_PARCSR
#include <HYPRE_IJ_mv.h>
#include <HYPRE_parcsr_ls.h>

#include <vector>

#include "fluid/linear_solver.hpp"

namespace urosim::fluid {

class BoomerAmgPcgSolver final : public LinearSolver {
 public:
  /// `local`: this rank's rows, boxes inside problem.extent; no two ranks' boxes may overlap.
  /// Rank r's global rows follow those of ranks 0..r-1, box by box, x fastest within one.
  /// Collective over dec.comm(): the setup (BoomerAMG's hierarchy) happens here.
  /// @throws InputError (on every rank) when the boxes overlap or leave problem.extent or their
  /// rows exceed hypre's 32-bit indices.
  BoomerAmgPcgSolver(const Decomposition& dec, const std::vector<Box>& local,
                     StencilProblem problem, SolverOptions options);
  ~BoomerAmgPcgSolver() override;
  BoomerAmgPcgSolver(const BoomerAmgPcgSolver&) = delete;
  BoomerAmgPcgSolver& operator=(const BoomerAmgPcgSolver&) = delete;

  SolveResult solve(PatchField& b, PatchField& x) override;
  SolveResult solve_capped(PatchField& b, PatchField& x, int max_iterations) override;
  bool singular() const override { return singular_; }

 private:
  int max_iterations_ = 0;
  int cap_ = 0;  // the cap of the solve under way
  // The preconditioner CG calls for a singular system: one V-cycle, then the output's mean
  // removed. `self` is this solver (hypre hands the precond_data back untouched).
  static HYPRE_Int mean_free_vcycle(HYPRE_Solver self, HYPRE_ParCSRMatrix a, HYPRE_ParVector r,
                                    HYPRE_ParVector z);
  static HYPRE_Int vcycle_setup(HYPRE_Solver self, HYPRE_ParCSRMatrix a, HYPRE_ParVector r,
                                HYPRE_ParVector z);

  MPI_Comm comm_;
  std::vector<Box> local_;
  double rows_ = 0;
  bool singular_ = true;
  std::vector<HYPRE_BigInt> indices_;  ///< this rank's global rows, in local_'s cell order
  std::vector<double> b_buf_, x_buf_;
  HYPRE_IJMatrix a_ = nullptr;
  HYPRE_IJVector b_ = nullptr, x_ = nullptr;
  HYPRE_IJVector ones_ = nullptr;  // the null space, for a singular system
  // The ParCSR objects the IJ ones hold (destroyed with them).
  HYPRE_ParCSRMatrix par_a_ = nullptr;
  HYPRE_ParVector par_b_ = nullptr, par_x_ = nullptr, par_ones_ = nullptr;
  HYPRE_Solver pcg_ = nullptr, amg_ = nullptr;
};

}  // namespace urosim::fluid
