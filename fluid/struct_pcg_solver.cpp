#include "fluid/struct_pcg_solver.hpp"

#include <array>

namespace urosim::fluid {

namespace {

// Stencil entries: centre, then -x, +x, -y, +y, -z, +z (StencilRow's order).
constexpr int kEntries = 7;
constexpr int kOffsets[kEntries][3] = {{0, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {0, -1, 0},
                                       {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};

// The box's extents as hypre wants them: inclusive upper corner.
void extents(const Box& b, std::array<HYPRE_Int, 3>& lo, std::array<HYPRE_Int, 3>& hi) {
  for (int d = 0; d < 3; ++d) {
    lo[d] = b.lo[d];
    hi[d] = b.hi[d] - 1;
  }
}

}  // namespace

StructPcgSolver::StructPcgSolver(const Decomposition& dec, const Box& local, StencilProblem problem,
                                 SolverOptions options)
    : comm_(dec.comm()), local_(local) {
  rows_ = static_cast<double>(problem.extent.num_cells());
  singular_ = is_singular(problem, dec.periodic(), local, comm_);
  std::array<HYPRE_Int, 3> lo{}, hi{};
  extents(local, lo, hi);

  HYPRE_StructGridCreate(comm_, 3, &grid_);
  HYPRE_StructGridSetExtents(grid_, lo.data(), hi.data());
  std::array<HYPRE_Int, 3> period{};
  for (int d = 0; d < 3; ++d)
    period[d] = dec.periodic()[d] ? problem.extent.size(d) : 0;
  HYPRE_StructGridSetPeriodic(grid_, period.data());
  HYPRE_StructGridAssemble(grid_);

  HYPRE_StructStencilCreate(3, kEntries, &stencil_);
  for (int e = 0; e < kEntries; ++e) {
    HYPRE_Int off[3] = {kOffsets[e][0], kOffsets[e][1], kOffsets[e][2]};
    HYPRE_StructStencilSetElement(stencil_, e, off);
  }

  HYPRE_StructMatrixCreate(comm_, grid_, stencil_, &a_);
  HYPRE_StructMatrixSetSymmetric(a_, 0);
  HYPRE_StructMatrixInitialize(a_);
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(local.num_cells()) * kEntries);
  for_each_cell(local, [&](int i, int j, int k) {
    const StencilRow row = stencil_row(problem, dec.periodic(), i, j, k);
    values.push_back(row.diagonal);
    values.insert(values.end(), row.off.begin(), row.off.end());
  });
  std::array<HYPRE_Int, kEntries> entries{};
  for (int e = 0; e < kEntries; ++e)
    entries[e] = e;
  HYPRE_StructMatrixSetBoxValues(a_, lo.data(), hi.data(), kEntries, entries.data(), values.data());
  HYPRE_StructMatrixAssemble(a_);

  HYPRE_StructVectorCreate(comm_, grid_, &b_);
  HYPRE_StructVectorInitialize(b_);
  HYPRE_StructVectorCreate(comm_, grid_, &x_);
  HYPRE_StructVectorInitialize(x_);

  HYPRE_StructPCGCreate(comm_, &pcg_);
  HYPRE_StructPCGSetTol(pcg_, options.tolerance);
  HYPRE_StructPCGSetMaxIter(pcg_, options.max_iterations);
  HYPRE_StructPCGSetTwoNorm(pcg_, 1);
  HYPRE_StructPFMGCreate(comm_, &pfmg_);
  HYPRE_StructPFMGSetMaxIter(pfmg_, 1);
  HYPRE_StructPFMGSetTol(pfmg_, 0.0);
  HYPRE_StructPFMGSetZeroGuess(pfmg_);
  // Symmetric red-black Gauss-Seidel keeps CG's preconditioner symmetric, but not once
  // coarsening leaves a periodic direction of odd length (down to 1 cell, its own neighbour):
  // there the colouring breaks and CG stalls (tests: WallsAndAThinPeriodicDirection). Weighted
  // Jacobi is symmetric on any grid.
  const bool any_periodic = dec.periodic()[0] || dec.periodic()[1] || dec.periodic()[2];
  HYPRE_StructPFMGSetRelaxType(pfmg_, any_periodic ? 1 : 2);
  HYPRE_StructPFMGSetNumPreRelax(pfmg_, 1);
  HYPRE_StructPFMGSetNumPostRelax(pfmg_, 1);
  HYPRE_StructPCGSetPrecond(pcg_, HYPRE_StructPFMGSolve, HYPRE_StructPFMGSetup, pfmg_);
  // Setup needs the vectors assembled (their values are set per solve).
  HYPRE_StructVectorAssemble(b_);
  HYPRE_StructVectorAssemble(x_);
  HYPRE_StructPCGSetup(pcg_, a_, b_, x_);
}

StructPcgSolver::~StructPcgSolver() {
  if (pcg_) HYPRE_StructPCGDestroy(pcg_);
  if (pfmg_) HYPRE_StructPFMGDestroy(pfmg_);
  if (x_) HYPRE_StructVectorDestroy(x_);
  if (b_) HYPRE_StructVectorDestroy(b_);
  if (a_) HYPRE_StructMatrixDestroy(a_);
  if (stencil_) HYPRE_StructStencilDestroy(stencil_);
  if (grid_) HYPRE_StructGridDestroy(grid_);
}

SolveResult StructPcgSolver::solve(const CellField& b, CellField& x) {
  std::array<HYPRE_Int, 3> lo{}, hi{};
  extents(local_, lo, hi);
  pack(b, local_, b_buf_);
  if (singular_) remove_mean(b_buf_, rows_, comm_);
  pack(x, local_, x_buf_);
  HYPRE_StructVectorSetBoxValues(b_, lo.data(), hi.data(), b_buf_.data());
  HYPRE_StructVectorSetBoxValues(x_, lo.data(), hi.data(), x_buf_.data());
  HYPRE_StructVectorAssemble(b_);
  HYPRE_StructVectorAssemble(x_);

  HYPRE_StructPCGSolve(pcg_, a_, b_, x_);
  SolveResult r;
  HYPRE_Int it = 0;
  HYPRE_StructPCGGetNumIterations(pcg_, &it);
  r.iterations = it;
  HYPRE_StructPCGGetFinalRelativeResidualNorm(pcg_, &r.relative_residual);

  HYPRE_StructVectorGetBoxValues(x_, lo.data(), hi.data(), x_buf_.data());
  if (singular_) remove_mean(x_buf_, rows_, comm_);
  std::size_t n = 0;
  for_each_cell(local_, [&](int i, int j, int k) { x(i, j, k) = x_buf_[n++]; });
  return r;
}

}  // namespace urosim::fluid
