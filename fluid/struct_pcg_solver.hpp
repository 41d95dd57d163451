#pragma once
/// PFMG-preconditioned CG through hypre's Struct interface (semicoarsening multigrid on the
/// box: the natural fit for a uniform Cartesian grid).
#include <HYPRE_struct_ls.h>

#include "fluid/linear_solver.hpp"

namespace urosim::fluid {

class StructPcgSolver final : public LinearSolver {
 public:
  StructPcgSolver(const Decomposition& dec, const Box& local, StencilProblem problem,
                  SolverOptions options);
  ~StructPcgSolver() override;
  StructPcgSolver(const StructPcgSolver&) = delete;
  StructPcgSolver& operator=(const StructPcgSolver&) = delete;

  SolveResult solve(const CellField& b, CellField& x) override;
  bool singular() const override { return singular_; }

 private:
  MPI_Comm comm_;
  Box local_;
  double rows_ = 0;
  bool singular_ = true;
  std::vector<double> b_buf_, x_buf_;
  HYPRE_StructGrid grid_ = nullptr;
  HYPRE_StructStencil stencil_ = nullptr;
  HYPRE_StructMatrix a_ = nullptr;
  HYPRE_StructVector b_ = nullptr, x_ = nullptr;
  HYPRE_StructSolver pcg_ = nullptr, pfmg_ = nullptr;
};

}  // namespace urosim::fluid
