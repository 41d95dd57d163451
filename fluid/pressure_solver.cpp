#include "fluid/pressure_solver.hpp"

#include <vector>

#include "common/error.hpp"

namespace urosim::fluid {

namespace {

// Stencil entries: centre, then -x, +x, -y, +y, -z, +z.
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

double global_sum(double local, MPI_Comm comm) {
  double s = 0;
  MPI_Allreduce(&local, &s, 1, MPI_DOUBLE, MPI_SUM, comm);
  return s;
}

}  // namespace

PressureSolver::PressureSolver(const Decomposition& dec, std::array<double, 3> spacing,
                               std::array<PressureFace, 6> faces, PressureSolverOptions options)
    : dec_(dec) {
  UROSIM_CHECK(options.tolerance > 0 && options.tolerance < 1,
               "fluid.pressure_solver.tolerance: ", options.tolerance, " must lie in (0, 1)");
  UROSIM_CHECK(options.max_iterations > 0,
               "fluid.pressure_solver.max_iterations: ", options.max_iterations, " must be > 0");
  const Box& box = dec.local();
  std::array<HYPRE_Int, 3> lo{}, hi{};
  extents(box, lo, hi);

  HYPRE_StructGridCreate(dec.comm(), 3, &grid_);
  HYPRE_StructGridSetExtents(grid_, lo.data(), hi.data());
  std::array<HYPRE_Int, 3> period{};
  for (int d = 0; d < 3; ++d)
    period[d] = dec.periodic()[d] ? dec.cells()[d] : 0;
  HYPRE_StructGridSetPeriodic(grid_, period.data());
  HYPRE_StructGridAssemble(grid_);

  HYPRE_StructStencilCreate(3, kEntries, &stencil_);
  for (int e = 0; e < kEntries; ++e) {
    HYPRE_Int off[3] = {kOffsets[e][0], kOffsets[e][1], kOffsets[e][2]};
    HYPRE_StructStencilSetElement(stencil_, e, off);
  }

  // -Lap_h: SPD (or semi-definite), as CG needs. Coefficients 1/h^2 per direction; a face on
  // the grid's boundary folds its ghost into the diagonal (Neumann: -c, Dirichlet: +c).
  for (int d = 0; d < 3; ++d)
    if (!dec.periodic()[d])
      for (int side = 0; side < 2; ++side)
        if (faces[2 * d + side] == PressureFace::kDirichlet) singular_ = false;
  HYPRE_StructMatrixCreate(dec.comm(), grid_, stencil_, &a_);
  HYPRE_StructMatrixInitialize(a_);
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(box.num_cells()) * kEntries);
  const std::array<double, 3> c{1.0 / (spacing[0] * spacing[0]), 1.0 / (spacing[1] * spacing[1]),
                                1.0 / (spacing[2] * spacing[2])};
  for (int k = box.lo[2]; k < box.hi[2]; ++k)
    for (int j = box.lo[1]; j < box.hi[1]; ++j)
      for (int i = box.lo[0]; i < box.hi[0]; ++i) {
        const std::array<int, 3> idx{i, j, k};
        double diag = 2.0 * (c[0] + c[1] + c[2]);
        std::array<double, 6> off{};
        for (int d = 0; d < 3; ++d)
          for (int side = 0; side < 2; ++side) {
            const bool boundary =
                !dec.periodic()[d] && (side == 0 ? idx[d] == 0 : idx[d] == dec.cells()[d] - 1);
            if (!boundary) {
              off[2 * d + side] = -c[d];
              continue;
            }
            diag += faces[2 * d + side] == PressureFace::kDirichlet ? c[d] : -c[d];
          }
        values.push_back(diag);
        values.insert(values.end(), off.begin(), off.end());
      }
  std::array<HYPRE_Int, kEntries> entries{};
  for (int e = 0; e < kEntries; ++e)
    entries[e] = e;
  HYPRE_StructMatrixSetBoxValues(a_, lo.data(), hi.data(), kEntries, entries.data(), values.data());
  HYPRE_StructMatrixAssemble(a_);

  HYPRE_StructVectorCreate(dec.comm(), grid_, &b_);
  HYPRE_StructVectorInitialize(b_);
  HYPRE_StructVectorCreate(dec.comm(), grid_, &x_);
  HYPRE_StructVectorInitialize(x_);

  HYPRE_StructPCGCreate(dec.comm(), &pcg_);
  HYPRE_StructPCGSetTol(pcg_, options.tolerance);
  HYPRE_StructPCGSetMaxIter(pcg_, options.max_iterations);
  HYPRE_StructPCGSetTwoNorm(pcg_, 1);
  HYPRE_StructPFMGCreate(dec.comm(), &pfmg_);
  HYPRE_StructPFMGSetMaxIter(pfmg_, 1);
  HYPRE_StructPFMGSetTol(pfmg_, 0.0);
  HYPRE_StructPFMGSetZeroGuess(pfmg_);
  HYPRE_StructPFMGSetRelaxType(pfmg_, 2);  // symmetric red-black Gauss-Seidel: keeps CG's SPD
  HYPRE_StructPFMGSetNumPreRelax(pfmg_, 1);
  HYPRE_StructPFMGSetNumPostRelax(pfmg_, 1);
  HYPRE_StructPCGSetPrecond(pcg_, HYPRE_StructPFMGSolve, HYPRE_StructPFMGSetup, pfmg_);
  // Setup needs the vectors assembled (their values are set per solve).
  HYPRE_StructVectorAssemble(b_);
  HYPRE_StructVectorAssemble(x_);
  HYPRE_StructPCGSetup(pcg_, a_, b_, x_);
}

PressureSolver::~PressureSolver() {
  if (pcg_) HYPRE_StructPCGDestroy(pcg_);
  if (pfmg_) HYPRE_StructPFMGDestroy(pfmg_);
  if (x_) HYPRE_StructVectorDestroy(x_);
  if (b_) HYPRE_StructVectorDestroy(b_);
  if (a_) HYPRE_StructMatrixDestroy(a_);
  if (stencil_) HYPRE_StructStencilDestroy(stencil_);
  if (grid_) HYPRE_StructGridDestroy(grid_);
}

PressureSolver::Result PressureSolver::solve(const CellField& rhs, CellField& p) {
  const Box& box = dec_.local();
  std::array<HYPRE_Int, 3> lo{}, hi{};
  extents(box, lo, hi);
  const double cells = static_cast<double>(dec_.cells()[0]) * dec_.cells()[1] * dec_.cells()[2];

  std::vector<double> b, x;
  pack(rhs, rhs.box(), b);
  double local = 0;
  for (double& v : b) {
    v = -v;  // the system is -Lap_h p = -rhs
    local += v;
  }
  if (singular_) {
    const double mean = global_sum(local, dec_.comm()) / cells;
    for (double& v : b)
      v -= mean;
  }
  pack(p, p.box(), x);
  HYPRE_StructVectorSetBoxValues(b_, lo.data(), hi.data(), b.data());
  HYPRE_StructVectorSetBoxValues(x_, lo.data(), hi.data(), x.data());
  HYPRE_StructVectorAssemble(b_);
  HYPRE_StructVectorAssemble(x_);

  HYPRE_StructPCGSolve(pcg_, a_, b_, x_);
  Result r;
  HYPRE_Int it = 0;
  HYPRE_StructPCGGetNumIterations(pcg_, &it);
  r.iterations = it;
  HYPRE_StructPCGGetFinalRelativeResidualNorm(pcg_, &r.relative_residual);

  HYPRE_StructVectorGetBoxValues(x_, lo.data(), hi.data(), x.data());
  double mean = 0;
  if (singular_) {
    double s = 0;
    for (double v : x)
      s += v;
    mean = global_sum(s, dec_.comm()) / cells;
  }
  std::size_t n = 0;
  for_each_cell(box, [&](int i, int j, int k) { p(i, j, k) = x[n++] - mean; });
  return r;
}

}  // namespace urosim::fluid
