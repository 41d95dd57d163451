#pragma once
/// hypre's conjugate gradient on a vector of immersed-boundary point values, with an operator
/// given as a function (matrix-free: each product is a spread, a pressure solve and an
/// interpolation). hypre's generic Krylov layer (krylov.h, hypre_PCGFunctionsCreate) takes the
/// vector operations as callbacks; the inner product is sum_k W_k x_k . y_k over every rank's
/// points, in which the forcing operator I P D is symmetric (D is I's adjoint in it, P an
/// orthogonal projection). Unpreconditioned: the operator's diagonal varies little.
#include <mpi.h>

#include <functional>
#include <span>
#include <vector>

namespace urosim::fluid {

struct PointPcgResult {
  int iterations = 0;
  double residual = 0;  ///< the final residual's norm, sqrt(sum W r . r)
};

class PointPcg {
 public:
  /// y = A x, both 3 values a point.
  using Apply = std::function<void(const std::vector<double>& x, std::vector<double>& y)>;

  /// @param weights  W per point (3 values each share it)
  PointPcg(MPI_Comm comm, std::vector<double> weights);
  ~PointPcg();
  PointPcg(const PointPcg&) = delete;
  PointPcg& operator=(const PointPcg&) = delete;

  /// Solves A x = b from x's content until sqrt(sum W r . r) <= absolute_tolerance or after
  /// max_iterations. Collective.
  PointPcgResult solve(const Apply& apply, const std::vector<double>& b, std::vector<double>& x,
                       double absolute_tolerance, int max_iterations);

  /// sqrt(sum W v . v) over all ranks. Collective.
  double norm(const std::vector<double>& v) const;

  // The callbacks' view of the problem (public for them; not an interface to use).
  struct Context {
    MPI_Comm comm;
    std::vector<double> weights;
    const Apply* apply = nullptr;
  };

 private:
  Context context_;
};

}  // namespace urosim::fluid
