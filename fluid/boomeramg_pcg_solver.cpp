#include "fluid/boomeramg_pcg_solver.hpp"

#include <array>
#include <limits>

// hypre 2.26 has no public axpy on a ParVector; its own drivers use this header too.
#include <_hypre_parcsr_mv.h>

#include "common/error.hpp"

namespace urosim::fluid {

namespace {

// The global row of any cell. IJ wants each rank's rows contiguous, so rank r's boxes are
// numbered after ranks 0..r-1's (box by box, x fastest within one); a neighbour's row needs the
// box that holds it, and only a gather tells a rank the others' boxes.
class RowNumbering {
 public:
  RowNumbering(const std::vector<Box>& local, MPI_Comm comm) {
    int size = 0;
    MPI_Comm_size(comm, &size);
    std::vector<int> mine;
    for (const Box& b : local)
      mine.insert(mine.end(), {b.lo[0], b.lo[1], b.lo[2], b.hi[0], b.hi[1], b.hi[2]});
    const int count = static_cast<int>(mine.size());
    std::vector<int> counts(size), displs(size + 1, 0);
    MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
    for (int r = 0; r < size; ++r)
      displs[r + 1] = displs[r] + counts[r];
    std::vector<int> all(displs[size]);
    MPI_Allgatherv(mine.data(), count, MPI_INT, all.data(), counts.data(), displs.data(), MPI_INT,
                   comm);
    rank_first_.assign(size + 1, 0);
    offsets_.assign(1, 0);
    for (int r = 0; r < size; ++r) {
      for (int at = displs[r]; at < displs[r + 1]; at += 6) {
        Box b;
        for (int d = 0; d < 3; ++d) {
          b.lo[d] = all[at + d];
          b.hi[d] = all[at + 3 + d];
        }
        boxes_.push_back(b);
        offsets_.push_back(offsets_.back() + (b.empty() ? 0 : b.num_cells()));
      }
      rank_first_[r + 1] = offsets_.back();
    }
  }

  long first(int rank) const { return rank_first_[rank]; }
  long total() const { return offsets_.back(); }

  /// Whether the boxes lie inside `extent` and are disjoint. The same answer on every rank
  /// (all hold the same boxes), so a check on it is collective-safe.
  bool disjoint_inside(const Box& extent) const {
    for (std::size_t r = 0; r < boxes_.size(); ++r) {
      const Box& b = boxes_[r];
      if (b.empty()) continue;
      for (int d = 0; d < 3; ++d)
        if (b.lo[d] < extent.lo[d] || b.hi[d] > extent.hi[d]) return false;
      for (std::size_t q = r + 1; q < boxes_.size(); ++q)
        if (!intersect(b, boxes_[q]).empty()) return false;
    }
    return true;
  }

  /// The row of cell (i, j, k), a cell of the tiled extent.
  HYPRE_BigInt row(int i, int j, int k) {
    // Most lookups are neighbours in the box of the previous one: try it before searching.
    if (!boxes_[hint_].contains(i, j, k)) {
      std::size_t r = 0;
      while (r + 1 < boxes_.size() && !boxes_[r].contains(i, j, k))
        ++r;
      UROSIM_ASSERT(boxes_[r].contains(i, j, k));
      hint_ = r;
    }
    const Box& b = boxes_[hint_];
    const long in_box =
        (static_cast<long>(k - b.lo[2]) * b.size(1) + (j - b.lo[1])) * b.size(0) + (i - b.lo[0]);
    return static_cast<HYPRE_BigInt>(offsets_[hint_] + in_box);
  }

 private:
  std::vector<Box> boxes_;
  std::vector<long> offsets_, rank_first_;
  std::size_t hint_ = 0;
};

// The neighbour of (i, j, k) on side `side` of direction d, wrapped across a periodic face
// (stencil_row has already zeroed the couplings beyond a non-periodic one).
std::array<int, 3> neighbour(const Box& extent, int d, int side, int i, int j, int k) {
  std::array<int, 3> n{i, j, k};
  n[d] += side == 0 ? -1 : 1;
  if (n[d] < extent.lo[d]) n[d] = extent.hi[d] - 1;
  if (n[d] >= extent.hi[d]) n[d] = extent.lo[d];
  return n;
}

}  // namespace

BoomerAmgPcgSolver::BoomerAmgPcgSolver(const Decomposition& dec, const std::vector<Box>& local,
                                       StencilProblem problem, SolverOptions options)
    : comm_(dec.comm()), local_(local) {
  check_rows(problem, local, comm_);
  singular_ = is_singular(problem, dec.periodic(), local, comm_);
  RowNumbering numbering(local, comm_);
  rows_ = static_cast<double>(numbering.total());
  UROSIM_CHECK(numbering.disjoint_inside(problem.extent),
               "fluid linear solver: the ranks' boxes overlap or leave the extent (each row on "
               "exactly one rank); pass each rank its own part of it as `local`");
  UROSIM_CHECK(numbering.total() <= std::numeric_limits<HYPRE_BigInt>::max(),
               "fluid linear solver: ", numbering.total(),
               " rows exceed hypre's 32-bit indices; use pfmg_pcg or a hypre built with "
               "--enable-bigint");

  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  const HYPRE_BigInt lower = static_cast<HYPRE_BigInt>(numbering.first(rank));
  const HYPRE_BigInt upper = static_cast<HYPRE_BigInt>(numbering.first(rank + 1)) - 1;

  // The rows as CSR: the diagonal first (where ParCSR's relaxation looks for it), then the
  // nonzero couplings. Two couplings can reach the same cell (a periodic direction of 1 or 2
  // cells): they are summed here, as the Struct interface's matvec sums them, because IJ's
  // SetValues sets a repeated column rather than adding to it.
  std::vector<HYPRE_Int> ncols, diag_sizes, offd_sizes;
  std::vector<HYPRE_BigInt> cols;
  std::vector<double> values;
  std::size_t n = 0;
  for (const Box& box : local)
    n += box.empty() ? 0 : static_cast<std::size_t>(box.num_cells());
  indices_.reserve(n);
  ncols.reserve(n);
  cols.reserve(7 * n);
  values.reserve(7 * n);
  for (const Box& box : local)
    for_each_cell(box, [&](int i, int j, int k) {
      const HYPRE_BigInt self = numbering.row(i, j, k);
      const StencilRow row = stencil_row(problem, dec.periodic(), i, j, k);
      const std::size_t start = cols.size();
      cols.push_back(self);
      values.push_back(row.diagonal);
      for (int e = 0; e < 6; ++e) {
        if (row.off[e] == 0) continue;
        const auto nb = neighbour(problem.extent, e / 2, e % 2, i, j, k);
        const HYPRE_BigInt c = numbering.row(nb[0], nb[1], nb[2]);
        std::size_t at = start;
        while (at < cols.size() && cols[at] != c)
          ++at;
        if (at == cols.size()) {
          cols.push_back(c);
          values.push_back(0);
        }
        values[at] += row.off[e];
      }
      indices_.push_back(self);
      ncols.push_back(static_cast<HYPRE_Int>(cols.size() - start));
      HYPRE_Int in_diag = 0;
      for (std::size_t at = start; at < cols.size(); ++at)
        in_diag += cols[at] >= lower && cols[at] <= upper;
      diag_sizes.push_back(in_diag);
      offd_sizes.push_back(ncols.back() - in_diag);
    });

  HYPRE_IJMatrixCreate(comm_, lower, upper, lower, upper, &a_);
  HYPRE_IJMatrixSetObjectType(a_, HYPRE_PARCSR);
  // Exact preallocation: without it hypre grows an auxiliary matrix row by row.
  HYPRE_IJMatrixSetDiagOffdSizes(a_, diag_sizes.data(), offd_sizes.data());
  HYPRE_IJMatrixInitialize(a_);
  HYPRE_IJMatrixSetValues(a_, static_cast<HYPRE_Int>(n), ncols.data(), indices_.data(), cols.data(),
                          values.data());
  HYPRE_IJMatrixAssemble(a_);
  HYPRE_IJMatrixGetObject(a_, reinterpret_cast<void**>(&par_a_));

  // Initialize allocates zeroed storage; the values arrive per solve.
  for (HYPRE_IJVector* v : {&b_, &x_}) {
    HYPRE_IJVectorCreate(comm_, lower, upper, v);
    HYPRE_IJVectorSetObjectType(*v, HYPRE_PARCSR);
    HYPRE_IJVectorInitialize(*v);
    HYPRE_IJVectorAssemble(*v);
  }
  HYPRE_IJVectorGetObject(b_, reinterpret_cast<void**>(&par_b_));
  HYPRE_IJVectorGetObject(x_, reinterpret_cast<void**>(&par_x_));

  // One V-cycle from a zero guess per CG iteration. HMIS coarsening with extended+i
  // interpolation (truncated to 4 entries a row), aggressive coarsening on the finest level: on a
  // 64^3 Poisson this cut the operator complexity from 4.1 to 1.4 and setup and solve by about
  // half, for 2-3 more iterations. The smoother is l1-scaled symmetric hybrid Gauss-Seidel (type
  // 8): symmetric, so the V-cycle is an SPD preconditioner and CG stays valid, and the l1 scaling
  // keeps it convergent on any number of ranks. R = P^T (the default) keeps the Galerkin
  // coarse operators symmetric. Strong threshold 0.25: against 0.5 on the 64^3 all-Neumann and
  // Dirichlet-in-z problems, 1 and 2 ranks, it took as many or fewer iterations (14-15 vs 14-16)
  // and 10-15% less solve time on 1 rank, the same on 2.
  HYPRE_BoomerAMGCreate(&amg_);
  HYPRE_BoomerAMGSetPrintLevel(amg_, 0);
  HYPRE_BoomerAMGSetCoarsenType(amg_, 10);
  HYPRE_BoomerAMGSetInterpType(amg_, 6);
  HYPRE_BoomerAMGSetPMaxElmts(amg_, 4);
  HYPRE_BoomerAMGSetAggNumLevels(amg_, 1);
  HYPRE_BoomerAMGSetRelaxType(amg_, 8);
  HYPRE_BoomerAMGSetNumSweeps(amg_, 1);
  HYPRE_BoomerAMGSetStrongThreshold(amg_, 0.25);
  HYPRE_BoomerAMGSetMaxIter(amg_, 1);
  HYPRE_BoomerAMGSetTol(amg_, 0.0);

  HYPRE_ParCSRPCGCreate(comm_, &pcg_);
  HYPRE_ParCSRPCGSetTol(pcg_, options.tolerance);
  HYPRE_ParCSRPCGSetMaxIter(pcg_, options.max_iterations);
  max_iterations_ = cap_ = options.max_iterations;
  HYPRE_ParCSRPCGSetTwoNorm(pcg_, 1);
  HYPRE_ParCSRPCGSetPrintLevel(pcg_, 0);
  if (shifted_condition(problem) < kDiagonalEnough) {
    // A well-conditioned Helmholtz system: diagonal scaling, no hierarchy to build or cycle.
    HYPRE_ParCSRPCGSetPrecond(pcg_, HYPRE_ParCSRDiagScale, HYPRE_ParCSRDiagScaleSetup, nullptr);
  } else if (singular_) {
    // The V-cycle of a singular matrix (its coarse levels nearly singular too) returns some
    // constant along with the correction; the matrix does not see it, so CG cannot control it,
    // and once it dwarfs the rest in x the residual climbs (64^3 all-Neumann, 2 ranks, threshold
    // 0.5: 8e-8 at iteration 14, then 2e-6 at 19; a periodic 16^2 x 8 box stopped at 1.5e-10
    // with HYPRE_ERROR_CONV). Removing the output's mean keeps every search direction in the
    // range, where the preconditioner is still symmetric; it fixed both.
    HYPRE_IJVectorCreate(comm_, lower, upper, &ones_);
    HYPRE_IJVectorSetObjectType(ones_, HYPRE_PARCSR);
    HYPRE_IJVectorInitialize(ones_);
    HYPRE_IJVectorAssemble(ones_);
    HYPRE_IJVectorGetObject(ones_, reinterpret_cast<void**>(&par_ones_));
    HYPRE_ParVectorSetConstantValues(par_ones_, 1.0);
    HYPRE_ParCSRPCGSetPrecond(pcg_, mean_free_vcycle, vcycle_setup,
                              reinterpret_cast<HYPRE_Solver>(this));
  } else {
    HYPRE_ParCSRPCGSetPrecond(pcg_, HYPRE_BoomerAMGSolve, HYPRE_BoomerAMGSetup, amg_);
  }
  // Builds BoomerAMG's hierarchy (the expensive part), once for all solves.
  HYPRE_ParCSRPCGSetup(pcg_, par_a_, par_b_, par_x_);
}

HYPRE_Int BoomerAmgPcgSolver::mean_free_vcycle(HYPRE_Solver self, HYPRE_ParCSRMatrix a,
                                               HYPRE_ParVector r, HYPRE_ParVector z) {
  const auto* s = reinterpret_cast<const BoomerAmgPcgSolver*>(self);
  const HYPRE_Int err = HYPRE_BoomerAMGSolve(s->amg_, a, r, z);
  double sum = 0;
  HYPRE_ParVectorInnerProd(s->par_ones_, z, &sum);
  hypre_ParVectorAxpy(-sum / s->rows_, reinterpret_cast<hypre_ParVector*>(s->par_ones_),
                      reinterpret_cast<hypre_ParVector*>(z));
  return err;
}

HYPRE_Int BoomerAmgPcgSolver::vcycle_setup(HYPRE_Solver self, HYPRE_ParCSRMatrix a,
                                           HYPRE_ParVector r, HYPRE_ParVector z) {
  return HYPRE_BoomerAMGSetup(reinterpret_cast<const BoomerAmgPcgSolver*>(self)->amg_, a, r, z);
}

BoomerAmgPcgSolver::~BoomerAmgPcgSolver() {
  if (pcg_) HYPRE_ParCSRPCGDestroy(pcg_);
  if (amg_) HYPRE_BoomerAMGDestroy(amg_);
  if (ones_) HYPRE_IJVectorDestroy(ones_);
  if (x_) HYPRE_IJVectorDestroy(x_);
  if (b_) HYPRE_IJVectorDestroy(b_);
  if (a_) HYPRE_IJMatrixDestroy(a_);
}

SolveResult BoomerAmgPcgSolver::solve(PatchField& b, PatchField& x) {
  b_buf_.clear();
  x_buf_.clear();
  for (std::size_t p = 0; p < local_.size(); ++p) {
    pack_append(b[p], local_[p], b_buf_);
    pack_append(x[p], local_[p], x_buf_);
  }
  if (singular_) remove_mean(b_buf_, comm_);
  const auto n = static_cast<HYPRE_Int>(indices_.size());
  HYPRE_IJVectorSetValues(b_, n, indices_.data(), b_buf_.data());
  HYPRE_IJVectorSetValues(x_, n, indices_.data(), x_buf_.data());
  HYPRE_IJVectorAssemble(b_);
  HYPRE_IJVectorAssemble(x_);

  HYPRE_ClearAllErrors();
  HYPRE_ParCSRPCGSolve(pcg_, par_a_, par_b_, par_x_);
  SolveResult r;
  HYPRE_Int it = 0;
  HYPRE_ParCSRPCGGetNumIterations(pcg_, &it);
  r.iterations = it;
  HYPRE_ParCSRPCGGetFinalRelativeResidualNorm(pcg_, &r.relative_residual);
  check_breakdown(HYPRE_CheckError(HYPRE_GetError(), HYPRE_ERROR_CONV) != 0, r, cap_);

  HYPRE_IJVectorGetValues(x_, n, indices_.data(), x_buf_.data());
  if (singular_) remove_mean(x_buf_, comm_);
  std::size_t at = 0;
  for (std::size_t p = 0; p < local_.size(); ++p)
    at = unpack(x[p], local_[p], x_buf_, at);
  return r;
}

SolveResult BoomerAmgPcgSolver::solve_capped(PatchField& b, PatchField& x, int max_iterations) {
  HYPRE_ParCSRPCGSetMaxIter(pcg_, max_iterations);
  cap_ = max_iterations;
  const SolveResult r = solve(b, x);
  cap_ = max_iterations_;
  HYPRE_ParCSRPCGSetMaxIter(pcg_, max_iterations_);
  return r;
}

}  // namespace urosim::fluid
