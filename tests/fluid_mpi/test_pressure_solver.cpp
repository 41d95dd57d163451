// The hypre solves of the pressure equation (fluid/linear_solver.hpp) against exact discrete
// solutions: on cell centres, sin and cos modes are eigenfunctions of the 7-point Laplacian with
// the boundary's ghost rule (periodic: sin(2 pi m x / L), lambda = -(4 / h^2) sin^2(pi m h / L);
// Neumann, ghost = inside: cos(pi m x / L); Dirichlet, ghost = -inside: sin(pi m x / L); both
// lambda = -(4 / h^2) sin^2(pi m h / (2 L))). With rhs = (lambda_x + lambda_y + lambda_z) u the
// discrete solution is u itself, so the error is the solver's alone: at a tolerance of 1e-12 it
// must be below 1e-9 of max |u| on any number of ranks (which is decomposition invariance).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "common/error.hpp"
#include "discrete_modes.hpp"
#include "fluid/grid.hpp"
#include "fluid/linear_solver.hpp"

namespace urosim::fluid {
namespace {

using modes::Axis;
using modes::Mode;

struct Outcome {
  double max_error = 0;
  SolveResult result;
  bool singular = false;
};

// Whether the IJ back end answers (it is built alongside the Struct one).
bool boomeramg_built() {
  try {
    const Decomposition dec(MPI_COMM_WORLD, {4, 4, 4}, {true, true, true}, {0, 0, 0}, 1);
    StencilProblem p;
    p.extent = {{0, 0, 0}, {4, 4, 4}};
    p.shift = 1;
    p.ghost = [](int, int, int, int) { return GhostRule::kNeumann; };
    make_linear_solver(SolverMethod::kBoomerAmgPcg, dec, dec.patches(), p);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

Outcome solve_mode(const std::array<Axis, 3>& ax, SolverMethod method = SolverMethod::kPfmgPcg) {
  const Decomposition dec(MPI_COMM_WORLD, {ax[0].cells, ax[1].cells, ax[2].cells},
                          {ax[0].mode == Mode::kPeriodic, ax[1].mode == Mode::kPeriodic,
                           ax[2].mode == Mode::kPeriodic});
  StencilProblem problem;
  problem.extent = {{0, 0, 0}, {ax[0].cells, ax[1].cells, ax[2].cells}};
  problem.spacing = {ax[0].h(), ax[1].h(), ax[2].h()};
  problem.ghost = [ax](int f, int, int, int) { return ax[f / 2].rule(); };
  auto solver = make_linear_solver(method, dec, dec.patches(), problem,
                                   {.tolerance = 1e-12, .max_iterations = 500});
  const double lambda = ax[0].lambda() + ax[1].lambda() + ax[2].lambda();
  PatchField rhs(dec.patches(), 1), p(dec.patches(), 1);
  auto u = [&](int i, int j, int k) { return ax[0].value(i) * ax[1].value(j) * ax[2].value(k); };
  for_each_cell(dec.local(), [&](int i, int j, int k) { rhs[0](i, j, k) = -lambda * u(i, j, k); });
  Outcome o;
  o.result = solver->solve(rhs, p);
  o.singular = solver->singular();
  double err = 0;
  for_each_cell(dec.local(), [&](int i, int j, int k) {
    err = std::max(err, std::abs(p[0](i, j, k) - u(i, j, k)));
  });
  MPI_Allreduce(&err, &o.max_error, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return o;
}

TEST(PressureSolver, PeriodicBoxExactDiscreteSolution) {
  const Outcome o =
      solve_mode({Axis{16, 1.0, Mode::kPeriodic, 1}, Axis{16, 2.0, Mode::kPeriodic, 2},
                  Axis{8, 0.5, Mode::kPeriodic, 1}});
  EXPECT_TRUE(o.singular);
  EXPECT_LT(o.max_error, 1e-9);
  EXPECT_LT(o.result.relative_residual, 1e-12);
  EXPECT_LT(o.result.iterations, 50);
}

TEST(PressureSolver, AllNeumannSingularCaseIsHandled) {
  // Uneven cell counts and spacings: PFMG coarsens what it can, CG does the rest.
  const Outcome o = solve_mode({Axis{12, 1.0, Mode::kNeumann, 1}, Axis{10, 0.5, Mode::kNeumann, 2},
                                Axis{9, 3.0, Mode::kNeumann, 1}});
  EXPECT_TRUE(o.singular);
  EXPECT_LT(o.max_error, 1e-9);
  EXPECT_LT(o.result.relative_residual, 1e-12);
  EXPECT_LT(o.result.iterations, 100);
}

// Unequal spacings, all-Neumann: without the mean-free preconditioner PFMG-CG stopped after 6
// iterations at a residual of 1e-3 and called it converged.
TEST(PressureSolver, SingularWithUnequalSpacingsReachesItsTolerance) {
  const Outcome o = solve_mode({Axis{16, 1.0, Mode::kNeumann, 1}, Axis{16, 0.75, Mode::kNeumann, 1},
                                Axis{16, 2.0, Mode::kNeumann, 1}});
  EXPECT_TRUE(o.singular);
  EXPECT_LT(o.result.relative_residual, 1e-12);
  EXPECT_LT(o.max_error, 1e-9);
}

TEST(PressureSolver, DirichletOutletCase) {
  // Pressure faces in z (inlet and outlet), walls in x, periodic in y.
  const Outcome o = solve_mode({Axis{10, 1.0, Mode::kNeumann, 1}, Axis{8, 1.0, Mode::kPeriodic, 1},
                                Axis{14, 2.0, Mode::kDirichlet, 3}});
  EXPECT_FALSE(o.singular);
  EXPECT_LT(o.max_error, 1e-9);
  EXPECT_LT(o.result.iterations, 100);
}

// A warm start from the solution itself needs no iteration to speak of.
TEST(PressureSolver, WarmStartFromTheSolution) {
  const std::array<Axis, 3> ax{Axis{12, 1.0, Mode::kNeumann, 1}, Axis{12, 1.0, Mode::kNeumann, 1},
                               Axis{12, 1.0, Mode::kDirichlet, 1}};
  const Decomposition dec(MPI_COMM_WORLD, {12, 12, 12}, {false, false, false});
  StencilProblem problem;
  problem.extent = {{0, 0, 0}, {12, 12, 12}};
  problem.spacing = {ax[0].h(), ax[1].h(), ax[2].h()};
  problem.ghost = [ax](int f, int, int, int) { return ax[f / 2].rule(); };
  auto solver = make_linear_solver(SolverMethod::kPfmgPcg, dec, dec.patches(), problem,
                                   {.tolerance = 1e-8, .max_iterations = 100});
  const double lambda = ax[0].lambda() + ax[1].lambda() + ax[2].lambda();
  PatchField rhs(dec.patches(), 0), p(dec.patches(), 0);
  for_each_cell(dec.local(), [&](int i, int j, int k) {
    p[0](i, j, k) = ax[0].value(i) * ax[1].value(j) * ax[2].value(k);
    rhs[0](i, j, k) = -lambda * p[0](i, j, k);
  });
  const auto cold_start = [&] {
    PatchField zero(dec.patches(), 0);
    return solver->solve(rhs, zero).iterations;
  }();
  const auto warm = solver->solve(rhs, p);
  EXPECT_LE(warm.iterations, 1);
  EXPECT_GT(cold_start, warm.iterations);
}

// The Crank-Nicolson viscous system of one velocity component: a shift alpha, and the faces on
// the walls held fixed. On the nodes 0..N of x with 0 and N fixed at zero, sin(pi m i / N) is an
// eigenfunction of the rows between, lambda = -(4 / h^2) sin^2(pi m / (2 N)); so
// (alpha - Lap_h) u = (alpha - lambda_sum) u has u for its exact discrete solution.
TEST(PressureSolver, ShiftedSystemWithFixedRows) {
  const int n = 12;
  const double h = 1.0 / n, alpha = 50.0;
  const Axis y{10, 1.0, Mode::kNeumann, 1}, z{8, 1.0, Mode::kPeriodic, 1};
  const Box extent{{0, 0, 0}, {n + 1, y.cells, z.cells}};
  const Decomposition dec(MPI_COMM_WORLD, {n, y.cells, z.cells}, {false, false, true});
  // The upper rank also holds the last node: the face box of x.
  const std::vector<Box> local{face_box(dec, dec.local(), 0)};
  EXPECT_EQ(local[0].hi[0], dec.local().hi[0] == n ? n + 1 : dec.local().hi[0]);
  StencilProblem problem;
  problem.extent = extent;
  problem.spacing = {h, y.h(), z.h()};
  problem.shift = alpha;
  problem.ghost = [](int, int, int, int) { return GhostRule::kNeumann; };
  problem.fixed = [n](int i, int, int) { return i == 0 || i == n; };
  for (auto method : {SolverMethod::kPfmgPcg, SolverMethod::kBoomerAmgPcg}) {
    if (method == SolverMethod::kBoomerAmgPcg && !boomeramg_built()) continue;
    auto solver = make_linear_solver(method, dec, local, problem,
                                     {.tolerance = 1e-12, .max_iterations = 300});
    EXPECT_FALSE(solver->singular());
    const double sx = std::sin(M_PI / (2.0 * n));
    const double lambda = -4.0 / (h * h) * sx * sx + y.lambda() + z.lambda();
    auto u = [&](int i, int j, int k) { return std::sin(M_PI * i / n) * y.value(j) * z.value(k); };
    PatchField b(local, 1), x(local, 1);
    for_each_cell(local[0], [&](int i, int j, int k) {
      b[0](i, j, k) = (i == 0 || i == n) ? 0.0 : (alpha - lambda) * u(i, j, k);
    });
    solver->solve(b, x);
    double err = 0, all = 0;
    for_each_cell(local[0], [&](int i, int j, int k) {
      err = std::max(err, std::abs(x[0](i, j, k) - u(i, j, k)));
    });
    MPI_Allreduce(&err, &all, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    EXPECT_LT(all, 1e-9);
  }
}

}  // namespace
}  // namespace urosim::fluid

namespace urosim::fluid {
namespace {

// The cavity's system: walls in x and y, a thin periodic z (all-Neumann, singular).
TEST(PressureSolver, WallsAndAThinPeriodicDirection) {
  for (int nz : {2, 4}) {
    const Outcome o =
        solve_mode({Axis{32, 1.0, Mode::kNeumann, 1}, Axis{32, 1.0, Mode::kNeumann, 2},
                    Axis{nz, 0.1, Mode::kPeriodic, 1}});
    EXPECT_TRUE(o.singular);
    EXPECT_LT(o.max_error, 1e-9) << nz;
    EXPECT_LT(o.result.iterations, 100) << nz;
  }
}

}  // namespace
}  // namespace urosim::fluid

namespace urosim::fluid {
namespace {

// A rank that leaves out rows of the system (without `exists` saying so) is refused on every
// rank, by both back ends: it would otherwise be solved as a different system.
TEST(PressureSolver, MissingRowsAreRefused) {
  const Decomposition dec(MPI_COMM_WORLD, {8, 8, 8}, {false, false, false});
  StencilProblem problem;
  problem.extent = {{0, 0, 0}, {8, 8, 8}};
  problem.ghost = [](int, int, int, int) { return GhostRule::kNeumann; };
  Box mine = dec.local();
  if (dec.rank() == 0) mine.hi[2] -= 1;
  for (auto method : {SolverMethod::kPfmgPcg, SolverMethod::kBoomerAmgPcg})
    EXPECT_THROW(make_linear_solver(method, dec, {mine}, problem), InputError);
}

}  // namespace
}  // namespace urosim::fluid
