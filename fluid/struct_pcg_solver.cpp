#include "fluid/struct_pcg_solver.hpp"

#include "common/error.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

// hypre 2.26 has no public inner product or axpy on a StructVector; its own solvers use these.
#include <_hypre_struct_mv.h>

namespace urosim::fluid {

namespace {

// Stencil entries: centre, then -x, +x, -y, +y, -z, +z (StencilRow's order).
constexpr int kEntries = 7;
constexpr int kOffsets[kEntries][3] = {{0, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {0, -1, 0},
                                       {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};

// f on every value of the vector's grid boxes (not its ghosts), in storage order.
template <class F>
void for_each_value(hypre_StructVector* v, F&& f) {
  hypre_BoxArray* boxes = hypre_StructGridBoxes(hypre_StructVectorGrid(v));
  hypre_BoxArray* space = hypre_StructVectorDataSpace(v);
  for (HYPRE_Int q = 0; q < hypre_BoxArraySize(boxes); ++q) {
    const hypre_Box* box = hypre_BoxArrayBox(boxes, q);
    const hypre_Box* data = hypre_BoxArrayBox(space, q);
    const HYPRE_Int* lo = hypre_BoxIMin(box);
    const HYPRE_Int* hi = hypre_BoxIMax(box);
    const HYPRE_Int* dlo = hypre_BoxIMin(data);
    const long nx = hypre_BoxSizeX(data), ny = hypre_BoxSizeY(data);
    double* values = hypre_StructVectorBoxData(v, q);
    for (HYPRE_Int k = lo[2]; k <= hi[2]; ++k)
      for (HYPRE_Int j = lo[1]; j <= hi[1]; ++j) {
        double* row = values + (lo[0] - dlo[0]) + nx * ((j - dlo[1]) + ny * (k - dlo[2]));
        for (HYPRE_Int i = 0; i <= hi[0] - lo[0]; ++i)
          f(row[i]);
      }
  }
}

// The box's extents as hypre wants them: inclusive upper corner.
void extents(const Box& b, std::array<HYPRE_Int, 3>& lo, std::array<HYPRE_Int, 3>& hi) {
  for (int d = 0; d < 3; ++d) {
    lo[d] = b.lo[d];
    hi[d] = b.hi[d] - 1;
  }
}

}  // namespace

StructPcgSolver::StructPcgSolver(const Decomposition& dec, const std::vector<Box>& local,
                                 StencilProblem problem, SolverOptions options)
    : comm_(dec.comm()), local_(local) {
  check_rows(problem, local, comm_);
  singular_ = is_singular(problem, dec.periodic(), local, comm_);
  std::array<HYPRE_Int, 3> lo{}, hi{};

  // One hypre box per patch: a reduced domain's removed blocks are simply not in the grid.
  HYPRE_StructGridCreate(comm_, 3, &grid_);
  for (const Box& box : local) {
    extents(box, lo, hi);
    HYPRE_StructGridSetExtents(grid_, lo.data(), hi.data());
  }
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
  HYPRE_StructMatrixSetSymmetric(a_, 1);  // half the off-diagonals stored, on every level
  HYPRE_StructMatrixInitialize(a_);
  std::array<HYPRE_Int, kEntries> entries{};
  for (int e = 0; e < kEntries; ++e)
    entries[e] = e;
  std::vector<double> values;
  for (const Box& box : local) {
    values.clear();
    values.reserve(static_cast<std::size_t>(box.num_cells()) * kEntries);
    for_each_cell(box, [&](int i, int j, int k) {
      const StencilRow row = stencil_row(problem, dec.periodic(), i, j, k);
      values.push_back(row.diagonal);
      values.insert(values.end(), row.off.begin(), row.off.end());
    });
    extents(box, lo, hi);
    HYPRE_StructMatrixSetBoxValues(a_, lo.data(), hi.data(), kEntries, entries.data(),
                                   values.data());
  }
  HYPRE_StructMatrixAssemble(a_);

  HYPRE_StructPCGCreate(comm_, &pcg_);
  HYPRE_StructPCGSetTol(pcg_, options.tolerance);
  HYPRE_StructPCGSetMaxIter(pcg_, options.max_iterations);
  max_iterations_ = cap_ = options.max_iterations;
  HYPRE_StructPCGSetTwoNorm(pcg_, 1);
  if (shifted_condition(problem) < kDiagonalEnough) {
    // A well-conditioned Helmholtz system: diagonal scaling, no hierarchy to build or cycle.
    HYPRE_StructPCGSetPrecond(pcg_, HYPRE_StructDiagScale, HYPRE_StructDiagScaleSetup, nullptr);
  } else {
    HYPRE_StructPFMGCreate(comm_, &pfmg_);
    HYPRE_StructPFMGSetMaxIter(pfmg_, 1);
    HYPRE_StructPFMGSetTol(pfmg_, 0.0);
    HYPRE_StructPFMGSetZeroGuess(pfmg_);
    // Symmetric red-black Gauss-Seidel keeps CG's preconditioner symmetric, but not once
    // coarsening leaves a periodic direction of odd length (down to 1 cell, its own neighbour):
    // there the colouring breaks and CG stalls (tests: WallsAndAThinPeriodicDirection). Weighted
    // Jacobi is symmetric on any grid, and costs hypre some 75 bytes a cell more (Domain 4).
    const bool any_periodic = dec.periodic()[0] || dec.periodic()[1] || dec.periodic()[2];
    HYPRE_StructPFMGSetRelaxType(pfmg_, any_periodic ? 1 : 2);
    if (dec.reduced()) {
      // Coarsened past the smallest box, a reduced domain's blocks fold onto shared coarse
      // cells and red-black's bottom grids degenerate (hypre #1535 sees it on a singular bottom
      // grid): CG broke down, stalled at its cap, or stopped at once "converged" with the
      // solution off by its whole size (ReducedDomain.RedBlackOnSmallBlocks; the ureter's 8^3
      // blocks). One level a halving of the smallest box's sides, no more (Domain 4 halved: 18).
      std::array<int, 3> mine{1 << 30, 1 << 30, 1 << 30}, least{};
      for (const Box& box : local)
        for (int d = 0; d < 3; ++d)
          mine[d] = std::min(mine[d], box.size(d));
      MPI_Allreduce(mine.data(), least.data(), 3, MPI_INT, MPI_MIN, comm_);
      int levels = 1;
      for (int d = 0; d < 3; ++d)
        for (int n = least[d]; n > 1; n /= 2)
          ++levels;
      HYPRE_StructPFMGSetMaxLevels(pfmg_, levels);
    }
    HYPRE_StructPFMGSetNumPreRelax(pfmg_, options.relax_sweeps);
    HYPRE_StructPFMGSetNumPostRelax(pfmg_, options.relax_sweeps);
    if (singular_) {
      // As for BoomerAMG: the V-cycle of a singular system returns some constant with its
      // correction, which CG cannot control; with unequal spacings PFMG-CG then stops early
      // (16^3 all-Neumann, spacings 1 : 0.75 : 2: residual 1e-3 after 6 iterations, reported
      // as converged). Removing the output's mean keeps CG in the range.
      double rows = 0;
      for (const Box& box : local)
        rows += static_cast<double>(box.num_cells());
      MPI_Allreduce(&rows, &rows_, 1, MPI_DOUBLE, MPI_SUM, comm_);
      HYPRE_StructPCGSetPrecond(pcg_, mean_free_vcycle, vcycle_setup,
                                reinterpret_cast<HYPRE_StructSolver>(this));
    } else {
      HYPRE_StructPCGSetPrecond(pcg_, HYPRE_StructPFMGSolve, HYPRE_StructPFMGSetup, pfmg_);
    }
  }
  // b and x, and the set-up that needs them, wait for the first solve: they are made on the
  // fields it is given.
}

namespace {

// The field's storage as hypre lays out a vector on the same boxes: each box grown by the
// ghosts, x fastest, one after another in the grid's order. Then the vector can be the field,
// not a copy of it.
bool same_layout(hypre_StructVector* v, const PatchField& f) {
  hypre_BoxArray* space = hypre_StructVectorDataSpace(v);
  if (hypre_BoxArraySize(space) != static_cast<HYPRE_Int>(f.size()) ||
      hypre_StructVectorDataSize(v) != static_cast<HYPRE_Int>(f.storage().size()))
    return false;
  for (std::size_t q = 0; q < f.size(); ++q) {
    if (hypre_StructVectorDataIndices(v)[q] != f[q].data().data() - f.storage().data())
      return false;
    hypre_Box* box = hypre_BoxArrayBox(space, q);
    for (int d = 0; d < 3; ++d)
      if (hypre_BoxIMin(box)[d] != f[q].grown().lo[d] ||
          hypre_BoxIMax(box)[d] != f[q].grown().hi[d] - 1)
        return false;
  }
  return true;
}

}  // namespace

// The fields lend their storage to hypre: 16 bytes a cell saved per solver, and the copies in
// and out of every solve. Layouts do not change during a run, so the first solve decides for
// all; a layout hypre would not share (never seen) falls back to copies.
StructPcgSolver::Vector StructPcgSolver::make_vector(PatchField& f, bool ghosts) const {
  Vector out;
  HYPRE_StructVectorCreate(comm_, grid_, &out.handle);
  auto* v = reinterpret_cast<hypre_StructVector*>(out.handle);
  // x needs a ghost layer for hypre's stencils; b none.
  HYPRE_Int layers[6];
  for (HYPRE_Int& g : layers)
    g = f.ghosts();
  int mine = f.size() == local_.size() && (!ghosts || f.ghosts() >= 1), all = 0;
  for (std::size_t q = 0; mine && q < f.size(); ++q)
    mine = f[q].box().lo == local_[q].lo && f[q].box().hi == local_[q].hi;
  if (mine) {
    hypre_StructVectorSetNumGhost(v, layers);
    hypre_StructVectorInitializeShell(v);
    mine = same_layout(v, f);
  }
  // Every rank's hypre vector has to be made alike: shell and borrowed data, or owned.
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, comm_);
  if (all) {
    hypre_StructVectorInitializeData(v, f.storage().data());
    out.borrowed = true;
  } else {
    HYPRE_StructVectorDestroy(out.handle);
    HYPRE_StructVectorCreate(comm_, grid_, &out.handle);
    HYPRE_StructVectorInitialize(out.handle);
  }
  HYPRE_StructVectorAssemble(out.handle);
  return out;
}

void StructPcgSolver::load(Vector& v, PatchField& f) const {
  if (v.borrowed) {
    if (!same_layout(reinterpret_cast<hypre_StructVector*>(v.handle), f))
      throw std::logic_error("StructPcgSolver: a field of another layout than the first solve's");
    // Another field of the same layout (a restored state): hypre reads it where it lies.
    hypre_StructVectorData(reinterpret_cast<hypre_StructVector*>(v.handle)) = f.storage().data();
    return;
  }
  std::array<HYPRE_Int, 3> lo{}, hi{}, glo{}, ghi{};
  for (std::size_t p = 0; p < local_.size(); ++p) {
    extents(local_[p], lo, hi);
    extents(f[p].grown(), glo, ghi);
    HYPRE_StructVectorSetBoxValues2(v.handle, lo.data(), hi.data(), glo.data(), ghi.data(),
                                    f[p].data().data());
  }
  HYPRE_StructVectorAssemble(v.handle);
}

HYPRE_Int StructPcgSolver::mean_free_vcycle(HYPRE_StructSolver self, HYPRE_StructMatrix a,
                                            HYPRE_StructVector r, HYPRE_StructVector z) {
  const auto* s = reinterpret_cast<const StructPcgSolver*>(self);
  const HYPRE_Int err = HYPRE_StructPFMGSolve(s->pfmg_, a, r, z);
  auto* out = reinterpret_cast<hypre_StructVector*>(z);
  // One pass for the sum and one for the shift; with a vector of ones (hypre's inner product
  // and axpy) it read a second vector in each, and stored it (8 bytes a cell).
  double mine = 0, sum = 0;
  for_each_value(out, [&](double& v) { mine += v; });
  MPI_Allreduce(&mine, &sum, 1, MPI_DOUBLE, MPI_SUM, s->comm_);
  const double mean = sum / s->rows_;
  for_each_value(out, [&](double& v) { v -= mean; });
  return err;
}

HYPRE_Int StructPcgSolver::vcycle_setup(HYPRE_StructSolver self, HYPRE_StructMatrix a,
                                        HYPRE_StructVector r, HYPRE_StructVector z) {
  return HYPRE_StructPFMGSetup(reinterpret_cast<const StructPcgSolver*>(self)->pfmg_, a, r, z);
}

StructPcgSolver::~StructPcgSolver() {
  if (pcg_) HYPRE_StructPCGDestroy(pcg_);
  if (pfmg_) HYPRE_StructPFMGDestroy(pfmg_);
  if (x_.handle) HYPRE_StructVectorDestroy(x_.handle);
  if (b_.handle) HYPRE_StructVectorDestroy(b_.handle);
  if (a_) HYPRE_StructMatrixDestroy(a_);
  if (stencil_) HYPRE_StructStencilDestroy(stencil_);
  if (grid_) HYPRE_StructGridDestroy(grid_);
}

namespace {

// The mean over all ranks of the field's values on the boxes.
double mean(const PatchField& f, const std::vector<Box>& boxes, MPI_Comm comm) {
  double local[2] = {0, 0}, sum[2] = {0, 0};
  for (std::size_t p = 0; p < boxes.size(); ++p) {
    for_each_cell(boxes[p], [&](int i, int j, int k) { local[0] += f[p](i, j, k); });
    local[1] += static_cast<double>(boxes[p].num_cells());
  }
  MPI_Allreduce(local, sum, 2, MPI_DOUBLE, MPI_SUM, comm);
  return sum[0] / sum[1];
}

void subtract(PatchField& f, const std::vector<Box>& boxes, double value) {
  for (std::size_t p = 0; p < boxes.size(); ++p)
    for_each_cell(boxes[p], [&](int i, int j, int k) { f[p](i, j, k) -= value; });
}

}  // namespace

SolveResult StructPcgSolver::solve(PatchField& b, PatchField& x) {
  if (singular_) subtract(b, local_, mean(b, local_, comm_));
  if (!b_.handle) {
    b_ = make_vector(b, false);
    x_ = make_vector(x, true);
  }
  load(b_, b);
  load(x_, x);
  if (!set_up_) {
    HYPRE_StructPCGSetup(pcg_, a_, b_.handle, x_.handle);
    set_up_ = true;
  }
  HYPRE_ClearAllErrors();
  HYPRE_StructPCGSolve(pcg_, a_, b_.handle, x_.handle);
  SolveResult r;
  HYPRE_Int it = 0;
  HYPRE_StructPCGGetNumIterations(pcg_, &it);
  r.iterations = it;
  HYPRE_StructPCGGetFinalRelativeResidualNorm(pcg_, &r.relative_residual);
  check_breakdown(HYPRE_CheckError(HYPRE_GetError(), HYPRE_ERROR_CONV) != 0, r, cap_);

  if (!x_.borrowed) {
    std::array<HYPRE_Int, 3> lo{}, hi{}, glo{}, ghi{};
    for (std::size_t p = 0; p < local_.size(); ++p) {
      extents(local_[p], lo, hi);
      extents(x[p].grown(), glo, ghi);
      HYPRE_StructVectorGetBoxValues2(x_.handle, lo.data(), hi.data(), glo.data(), ghi.data(),
                                      x[p].data().data());
    }
  }
  if (singular_) subtract(x, local_, mean(x, local_, comm_));
  return r;
}

SolveResult StructPcgSolver::solve_capped(PatchField& b, PatchField& x, int max_iterations) {
  HYPRE_StructPCGSetMaxIter(pcg_, max_iterations);
  cap_ = max_iterations;
  const SolveResult r = solve(b, x);
  cap_ = max_iterations_;
  HYPRE_StructPCGSetMaxIter(pcg_, max_iterations_);
  return r;
}

}  // namespace urosim::fluid
