#include "fluid/linear_solver.hpp"

#include "common/error.hpp"
#include "fluid/boomeramg_pcg_solver.hpp"
#include "fluid/struct_pcg_solver.hpp"

namespace urosim::fluid {

const std::vector<std::string>& solver_method_names() {
  static const std::vector<std::string> names{"pfmg_pcg", "boomeramg_pcg"};
  return names;
}

SolverMethod solver_method(const std::string& name) {
  if (name == "boomeramg_pcg") return SolverMethod::kBoomerAmgPcg;
  UROSIM_CHECK(name == "pfmg_pcg", "fluid.pressure_solver.method: '", name,
               "' unknown; accepted: pfmg_pcg, boomeramg_pcg");
  return SolverMethod::kPfmgPcg;
}

std::unique_ptr<LinearSolver> make_linear_solver(SolverMethod method, const Decomposition& dec,
                                                 const std::vector<Box>& local,
                                                 StencilProblem problem, SolverOptions options) {
  UROSIM_CHECK(options.tolerance > 0 && options.tolerance < 1,
               "fluid.pressure_solver.tolerance: ", options.tolerance, " must lie in (0, 1)");
  UROSIM_CHECK(options.max_iterations > 0,
               "fluid.pressure_solver.max_iterations: ", options.max_iterations, " must be > 0");
  switch (method) {
    case SolverMethod::kPfmgPcg:
      return std::make_unique<StructPcgSolver>(dec, local, std::move(problem), options);
    case SolverMethod::kBoomerAmgPcg:
      return std::make_unique<BoomerAmgPcgSolver>(dec, local, std::move(problem), options);
  }
  throw InputError("fluid.pressure_solver.method: unknown; accepted: pfmg_pcg, boomeramg_pcg");
}

void remove_mean(std::vector<double>& v, MPI_Comm comm) {
  double local[2] = {0, static_cast<double>(v.size())}, sum[2] = {0, 0};
  for (double x : v)
    local[0] += x;
  MPI_Allreduce(local, sum, 2, MPI_DOUBLE, MPI_SUM, comm);
  const double mean = sum[0] / sum[1];
  for (double& x : v)
    x -= mean;
}

void check_breakdown(bool flagged, const SolveResult& r, int cap) {
  if (flagged && r.iterations < cap && !(r.relative_residual > 0 && r.relative_residual < 1))
    throw RunError(cat("linear solve: hypre's CG broke down after ", r.iterations,
                       " iteration(s) without converging; accepted: another "
                       "fluid.pressure_solver.method (boomeramg_pcg, pfmg_pcg)"));
}

}  // namespace urosim::fluid
