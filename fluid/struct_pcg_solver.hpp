#pragma once
/// PFMG-preconditioned CG through hypre's Struct interface (semicoarsening multigrid on the
/// box: the natural fit for a uniform Cartesian grid).
#include <HYPRE_struct_ls.h>

#include "fluid/linear_solver.hpp"

namespace urosim::fluid {

class StructPcgSolver final : public LinearSolver {
 public:
  StructPcgSolver(const Decomposition& dec, const std::vector<Box>& local, StencilProblem problem,
                  SolverOptions options);
  ~StructPcgSolver() override;
  StructPcgSolver(const StructPcgSolver&) = delete;
  StructPcgSolver& operator=(const StructPcgSolver&) = delete;

  SolveResult solve(PatchField& b, PatchField& x) override;
  SolveResult solve_capped(PatchField& b, PatchField& x, int max_iterations) override;
  bool singular() const override { return singular_; }

 private:
  MPI_Comm comm_;
  std::vector<Box> local_;
  bool singular_ = true;
  HYPRE_StructGrid grid_ = nullptr;
  HYPRE_StructStencil stencil_ = nullptr;
  HYPRE_StructMatrix a_ = nullptr;
  // A hypre vector, on a field's storage (borrowed) or on its own.
  struct Vector {
    HYPRE_StructVector handle = nullptr;
    bool borrowed = false;
  };
  Vector make_vector(PatchField& f, bool ghosts) const;
  // Points v at f (borrowed) or copies f's values in.
  void load(Vector& v, PatchField& f) const;
  Vector b_, x_;
  bool set_up_ = false;
  int max_iterations_ = 0;
  int cap_ = 0;  // the cap of the solve under way
  HYPRE_StructSolver pcg_ = nullptr, pfmg_ = nullptr;
  double rows_ = 0;  // a singular system's rows over all ranks: the V-cycle output's mean

  // The preconditioner of a singular system: one PFMG cycle, then the output's mean removed.
  // `self` is this solver (hypre hands the precond_data back untouched); the object is
  // non-copyable, so the pointer stays valid.
  static HYPRE_Int mean_free_vcycle(HYPRE_StructSolver self, HYPRE_StructMatrix a,
                                    HYPRE_StructVector r, HYPRE_StructVector z);
  static HYPRE_Int vcycle_setup(HYPRE_StructSolver self, HYPRE_StructMatrix a, HYPRE_StructVector r,
                                HYPRE_StructVector z);
};

}  // namespace urosim::fluid
