// The IJ/ParCSR back end (fluid/boomeramg_pcg_solver.hpp) against the same exact discrete
// solutions as the Struct one (test_pressure_solver.cpp: a product of sin / cos modes is an
// eigenfunction of the 7-point Laplacian under the boundary's ghost rule, so with
// rhs = -(lambda_x + lambda_y + lambda_z) u the discrete solution is u and the error is the
// solver's alone), and against PFMG itself where rules change along a face, which only the
// per-row assembly sees. At a tolerance of 1e-12 both must agree to 1e-9 on any number of ranks.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "discrete_modes.hpp"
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

double global_max(double v) {
  double all = 0;
  MPI_Allreduce(&v, &all, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return all;
}

// `dims`: the process grid (0: free), to keep a direction of 2 cells on one rank.
Outcome solve_mode(const std::array<Axis, 3>& ax, std::array<int, 3> dims = {0, 0, 0}) {
  const Decomposition dec(
      MPI_COMM_WORLD, {ax[0].cells, ax[1].cells, ax[2].cells},
      {ax[0].mode == Mode::kPeriodic, ax[1].mode == Mode::kPeriodic, ax[2].mode == Mode::kPeriodic},
      dims);
  StencilProblem problem;
  problem.extent = {{0, 0, 0}, {ax[0].cells, ax[1].cells, ax[2].cells}};
  problem.spacing = {ax[0].h(), ax[1].h(), ax[2].h()};
  problem.ghost = [ax](int f, int, int, int) { return ax[f / 2].rule(); };
  auto solver = make_linear_solver(SolverMethod::kBoomerAmgPcg, dec, dec.patches(), problem,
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
  o.max_error = global_max(err);
  return o;
}

TEST(BoomerAmgSolver, PeriodicBoxExactDiscreteSolution) {
  const Outcome o =
      solve_mode({Axis{16, 1.0, Mode::kPeriodic, 1}, Axis{16, 2.0, Mode::kPeriodic, 2},
                  Axis{8, 0.5, Mode::kPeriodic, 1}});
  EXPECT_TRUE(o.singular);
  EXPECT_LT(o.max_error, 1e-9);
  EXPECT_LT(o.result.relative_residual, 1e-12);
  EXPECT_LT(o.result.iterations, 50);
}

TEST(BoomerAmgSolver, AllNeumannSingularCaseIsHandled) {
  const Outcome o = solve_mode({Axis{12, 1.0, Mode::kNeumann, 1}, Axis{10, 0.5, Mode::kNeumann, 2},
                                Axis{9, 3.0, Mode::kNeumann, 1}});
  EXPECT_TRUE(o.singular);
  EXPECT_LT(o.max_error, 1e-9);
  EXPECT_LT(o.result.iterations, 100);
}

TEST(BoomerAmgSolver, DirichletOutletCase) {
  // Pressure faces in z (inlet and outlet), walls in x, periodic in y.
  const Outcome o = solve_mode({Axis{10, 1.0, Mode::kNeumann, 1}, Axis{8, 1.0, Mode::kPeriodic, 1},
                                Axis{14, 2.0, Mode::kDirichlet, 3}});
  EXPECT_FALSE(o.singular);
  EXPECT_LT(o.max_error, 1e-9);
  EXPECT_LT(o.result.iterations, 100);
}

// A periodic direction of 2 cells: the -z and +z neighbours are one cell, and its two couplings
// must be summed into one matrix entry (sin(2 pi z / L) is still exact there, lambda = -4 / h^2).
TEST(BoomerAmgSolver, PeriodicDirectionOfTwoCells) {
  const Outcome o =
      solve_mode({Axis{12, 1.0, Mode::kNeumann, 1}, Axis{10, 1.0, Mode::kDirichlet, 1},
                  Axis{2, 0.25, Mode::kPeriodic, 1}},
                 {0, 0, 1});
  EXPECT_FALSE(o.singular);
  EXPECT_LT(o.max_error, 1e-9);
}

// Dirichlet on only part of the outlet face (j below half the extent), Neumann elsewhere, periodic
// in x: the rule changes from row to row along one face. No closed form; PFMG and BoomerAMG
// build the matrix through different interfaces, so agreeing to 1e-9 checks the assembly.
TEST(BoomerAmgSolver, MatchesPfmgWithPerRowGhostRules) {
  const std::array<int, 3> cells{14, 12, 10};
  const Decomposition dec(MPI_COMM_WORLD, cells, {true, false, false});
  StencilProblem problem;
  problem.extent = {{0, 0, 0}, cells};
  problem.spacing = {1.0 / 14, 0.8 / 12, 1.5 / 10};
  const int half = problem.extent.hi[1] / 2;
  problem.ghost = [half](int f, int, int j, int) {
    return f == 5 && j < half ? GhostRule::kDirichlet : GhostRule::kNeumann;
  };
  // Smooth but no eigenfunction: products and sums of unrelated modes.
  PatchField rhs(dec.patches(), 1);
  for_each_cell(dec.local(), [&](int i, int j, int k) {
    const double x = (i + 0.5) / cells[0], y = (j + 0.5) / cells[1], z = (k + 0.5) / cells[2];
    rhs[0](i, j, k) = std::sin(2 * M_PI * x) * std::cos(1.3 * y + 0.4) + std::exp(z) * y * (1 - y) +
                      0.5 * std::cos(3.1 * x * z);
  });
  std::array<PatchField, 2> x{PatchField(dec.patches(), 1), PatchField(dec.patches(), 1)};
  const std::array<SolverMethod, 2> methods{SolverMethod::kPfmgPcg, SolverMethod::kBoomerAmgPcg};
  for (int s = 0; s < 2; ++s) {
    auto solver = make_linear_solver(methods[s], dec, dec.patches(), problem,
                                     {.tolerance = 1e-12, .max_iterations = 500});
    EXPECT_FALSE(solver->singular());
    EXPECT_LT(solver->solve(rhs, x[s]).relative_residual, 1e-12);
  }
  double diff = 0, size = 0;
  for_each_cell(dec.local(), [&](int i, int j, int k) {
    diff = std::max(diff, std::abs(x[0][0](i, j, k) - x[1][0](i, j, k)));
    size = std::max(size, std::abs(x[0][0](i, j, k)));
  });
  EXPECT_GT(global_max(size), 1e-2);  // a solution worth comparing
  EXPECT_LT(global_max(diff), 1e-9);
}

// A warm start from the solution itself needs no iteration to speak of.
TEST(BoomerAmgSolver, WarmStartFromTheSolution) {
  const std::array<Axis, 3> ax{Axis{12, 1.0, Mode::kNeumann, 1}, Axis{12, 1.0, Mode::kNeumann, 1},
                               Axis{12, 1.0, Mode::kDirichlet, 1}};
  const Decomposition dec(MPI_COMM_WORLD, {12, 12, 12}, {false, false, false});
  StencilProblem problem;
  problem.extent = {{0, 0, 0}, {12, 12, 12}};
  problem.spacing = {ax[0].h(), ax[1].h(), ax[2].h()};
  problem.ghost = [ax](int f, int, int, int) { return ax[f / 2].rule(); };
  auto solver = make_linear_solver(SolverMethod::kBoomerAmgPcg, dec, dec.patches(), problem,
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

// Rows given twice (rank 0 lists its box twice), or rows outside the extent (the ranks at the top
// in z reach one layer beyond it), cannot be numbered: the constructor says so on every rank,
// so no rank is left waiting in a collective.
TEST(BoomerAmgSolver, RejectsBoxesThatOverlapOrLeaveTheExtent) {
  const Decomposition dec(MPI_COMM_WORLD, {8, 8, 8}, {false, false, false});
  StencilProblem problem;
  problem.extent = {{0, 0, 0}, {8, 8, 8}};
  problem.ghost = [](int, int, int, int) { return GhostRule::kNeumann; };
  std::vector<Box> twice{dec.local()};
  if (dec.rank() == 0) twice.push_back(dec.local());
  EXPECT_THROW(make_linear_solver(SolverMethod::kBoomerAmgPcg, dec, twice, problem), InputError);
  Box beyond = dec.local();
  if (beyond.hi[2] == 8) beyond.hi[2] += 1;
  EXPECT_THROW(make_linear_solver(SolverMethod::kBoomerAmgPcg, dec, {beyond}, problem), InputError);
}

}  // namespace
}  // namespace urosim::fluid
