#include "fluid/point_pcg.hpp"

#include <HYPRE_krylov.h>
#include <krylov.h>

#include <cmath>
#include <cstdlib>

#include "common/error.hpp"

namespace urosim::fluid {

namespace {

// hypre's vectors: the values and the context whose weights and communicator the inner
// product needs (hypre passes no matrix to it), so that no state outlives a solve.
struct PVec {
  std::vector<double> v;
  const PointPcg::Context* ctx;
};
PVec& vec(void* v) {
  return *static_cast<PVec*>(v);
}
const PointPcg::Context& ctx(void* a) {
  return *static_cast<const PointPcg::Context*>(a);
}

void* alloc(std::size_t count, std::size_t size, HYPRE_MemoryLocation) {
  return std::calloc(count, size);
}
HYPRE_Int release(void* p) {
  std::free(p);
  return 0;
}
HYPRE_Int comm_info(void* a, HYPRE_Int* id, HYPRE_Int* n) {
  MPI_Comm_rank(ctx(a).comm, id);
  MPI_Comm_size(ctx(a).comm, n);
  return 0;
}
void* create_vector(void* like) {
  return new PVec{std::vector<double>(vec(like).v.size(), 0.0), vec(like).ctx};
}
HYPRE_Int destroy_vector(void* v) {
  delete static_cast<PVec*>(v);
  return 0;
}
void* matvec_create(void*, void*) {
  return nullptr;
}
HYPRE_Int matvec(void*, HYPRE_Complex alpha, void* a, void* x, HYPRE_Complex beta, void* y) {
  std::vector<double> ax(vec(x).v.size());
  (*ctx(a).apply)(vec(x).v, ax);
  std::vector<double>& out = vec(y).v;
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = alpha * ax[i] + (beta == 0 ? 0.0 : beta * out[i]);
  return 0;
}
HYPRE_Int matvec_destroy(void*) {
  return 0;
}
HYPRE_Real inner(void* x, void* y) {
  const std::vector<double>&a = vec(x).v, &b = vec(y).v;
  const PointPcg::Context& c = *vec(x).ctx;
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    s += c.weights[i / 3] * a[i] * b[i];
  double all = 0;
  MPI_Allreduce(&s, &all, 1, MPI_DOUBLE, MPI_SUM, c.comm);
  return all;
}
HYPRE_Int copy(void* x, void* y) {
  vec(y).v = vec(x).v;
  return 0;
}
HYPRE_Int clear(void* x) {
  std::fill(vec(x).v.begin(), vec(x).v.end(), 0.0);
  return 0;
}
HYPRE_Int scale(HYPRE_Complex alpha, void* x) {
  for (double& v : vec(x).v)
    v *= alpha;
  return 0;
}
HYPRE_Int axpy(HYPRE_Complex alpha, void* x, void* y) {
  std::vector<double>& out = vec(y).v;
  const std::vector<double>& in = vec(x).v;
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] += alpha * in[i];
  return 0;
}
HYPRE_Int precond_setup(void*, void*, void*, void*) {
  return 0;
}
HYPRE_Int identity(void*, void*, void* b, void* x) {
  vec(x).v = vec(b).v;
  return 0;
}

}  // namespace

PointPcg::PointPcg(MPI_Comm comm, std::vector<double> weights)
    : context_{comm, std::move(weights), nullptr} {}

PointPcg::~PointPcg() = default;

double PointPcg::norm(const std::vector<double>& v) const {
  PVec w{v, &context_};
  return std::sqrt(inner(&w, &w));
}

PointPcgResult PointPcg::solve(const Apply& apply, const std::vector<double>& b,
                               std::vector<double>& x, double absolute_tolerance,
                               int max_iterations) {
  UROSIM_CHECK(b.size() == x.size() && b.size() == 3 * context_.weights.size(),
               "point PCG: ", b.size(), " right-hand-side and ", x.size(), " unknown values for ",
               context_.weights.size(), " points");
  context_.apply = &apply;
  PVec vb{b, &context_}, vx{std::move(x), &context_};
  const double b_norm = std::sqrt(inner(&vb, &vb));
  // In chunks, each restarted from the true residual: points denser than the kernel resolves
  // make the operator nearly singular with a part of b outside its range (the slip floor), and
  // CG, past that floor, grows the force along the null directions. A chunk that does not cut
  // the residual by a third ends the solve at the best iterate.
  constexpr int kChunk = 8;
  PointPcgResult r{0, b_norm};
  std::vector<double> best = vx.v;
  while (r.iterations < max_iterations && r.residual > absolute_tolerance) {
    hypre_PCGFunctions* f = hypre_PCGFunctionsCreate(
        alloc, release, comm_info, create_vector, destroy_vector, matvec_create, matvec,
        matvec_destroy, inner, copy, clear, scale, axpy, precond_setup, identity);
    void* solver = hypre_PCGCreate(f);
    const auto h = static_cast<HYPRE_Solver>(solver);
    HYPRE_PCGSetTol(h, 0.0);
    HYPRE_PCGSetAbsoluteTol(h, absolute_tolerance);
    HYPRE_PCGSetMaxIter(h, std::min(kChunk, max_iterations - r.iterations));
    HYPRE_PCGSetTwoNorm(h, 1);
    auto* a = reinterpret_cast<HYPRE_Matrix>(&context_);
    HYPRE_PCGSetup(h, a, reinterpret_cast<HYPRE_Vector>(&vb), reinterpret_cast<HYPRE_Vector>(&vx));
    HYPRE_PCGSolve(h, a, reinterpret_cast<HYPRE_Vector>(&vb), reinterpret_cast<HYPRE_Vector>(&vx));
    HYPRE_Int iterations = 0;
    HYPRE_Real relative = 0;
    HYPRE_PCGGetNumIterations(h, &iterations);
    HYPRE_PCGGetFinalRelativeResidualNorm(h, &relative);
    hypre_PCGDestroy(solver);
    HYPRE_ClearAllErrors();  // stopping at the cap is reported, not an error
    r.iterations += std::max<int>(iterations, 1);
    const double residual = relative * b_norm;
    if (residual > r.residual * (2.0 / 3.0)) {
      if (residual < r.residual) {
        best = vx.v;
        r.residual = residual;
      }
      break;
    }
    best = vx.v;
    r.residual = residual;
  }
  x = std::move(best);
  context_.apply = nullptr;
  return r;
}

}  // namespace urosim::fluid
