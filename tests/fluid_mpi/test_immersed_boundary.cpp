// The immersed boundary's forcing loop (fluid/immersed_boundary.hpp) on a case with an exact
// answer, on whatever number of ranks ctest starts: two rigid planes of points in a box periodic
// along x and z, a uniform body force along x, Stokes flow (Re 0.05) run to steady state. Between
// the planes the flow is plane Poiseuille, u = G (y - a)(b - y) / (2 mu).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "fluid/boundary_conditions.hpp"
#include "fluid/decomposition.hpp"
#include "fluid/immersed_boundary.hpp"
#include "fluid/navier_stokes.hpp"
#include "fluid_mpi/world.hpp"

namespace urosim::fluid {
namespace {

using namespace testing_world;

struct Channel {
  static constexpr double kA = 0.2, kB = 0.8, kG = 1.0, kMu = 1.0;  // cm, cm, dyn/cm3, P
  Grid grid;
  Decomposition dec;
  BoundaryConditions bc;
  NavierStokes ns;
  ImmersedBoundary ib;
  // ny cells across the 1 cm box, cubic cells, 4 of them along x and z.
  Channel(int ny, bool single_pass)
      : grid{{4, ny, 4}, {0, 0, 0}, {4.0 / ny, 1.0, 4.0 / ny}, {true, false, true}},
        dec(MPI_COMM_WORLD, grid.cells, grid.periodic, {1, 0, 1}),  // ranks across the planes
        bc(grid,
           [] {
             std::array<std::vector<BoundaryEntry>, 6> faces;
             for (int f = 0; f < 6; ++f) {
               BoundaryEntry e;
               e.type = f / 2 == 1 ? BcType::kFreeSlip : BcType::kPeriodic;
               faces[f].push_back(e);
             }
             return faces;
           }()),
        ns(
            grid, dec, bc, FluidProperties{1.0, kMu, {kG, 0, 0}},
            [] {
              StepOptions o;
              o.pressure.tolerance = 1e-10;
              o.crank_nicolson = true;  // Re 0.05: the viscous limit would rule an explicit step
              o.viscous = o.pressure;
              return o;
            }(),
            2),
        ib(ns, IbOptions{DeltaKernel::kPeskin4, 1e-4, 200, single_pass}) {
    // Points a cell apart on each plane, each standing for h x h of it and one cell thick.
    std::vector<IbPoint> points;
    const double h = grid.h(0), volume = h * h * h;
    for (double y : {kA, kB})
      for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 4; ++k) {
          const IbPoint p{{(i + 0.25) * h, y, (k + 0.5) * h}, volume};
          if (ib.transfer().patch_of(p.x) >= 0) points.push_back(p);
        }
    std::vector<long> ids(points.size());
    for (std::size_t k = 0; k < ids.size(); ++k)
      ids[k] = static_cast<long>(k);
    ib.set_points(points, ids, std::vector<std::array<double, 3>>(points.size(), {0, 0, 0}));
    ns.apply_boundaries();
  }
  static double exact(double y) { return kG * (y - kA) * (kB - y) / (2 * kMu); }
};

struct ChannelResult {
  double error = 0;  // max |u - exact| over the cells between the planes, over the peak
  IbStepResult last;
  long pressure_iterations = 0;  // over the run
  double force = 0, body = 0;    // the walls' x force on the fluid, the box's body force (dyn)
};

// From rest to t = 1 s (2.8 of the gap's viscous times: steady to e^-27) at dt 2e-3 s.
ChannelResult run_channel(int ny, bool single_pass = false) {
  Channel ch(ny, single_pass);
  ChannelResult r;
  for (int n = 0; n < 500; ++n) {
    r.last = ch.ib.step(2e-3);
    r.pressure_iterations += r.last.pressure_iterations;
    if (!r.last.converged) ADD_FAILURE() << "step " << n << ": slip " << r.last.slip;
  }
  double worst = 0;
  const auto& u = ch.ns.state().u[0];
  for (std::size_t q = 0; q < u.size(); ++q)
    for_each_cell(u[q].box(), [&](int i, int j, int k) {
      const double y = ch.grid.centre(1, j);
      if (y > Channel::kA + 0.1 && y < Channel::kB - 0.1)
        worst = std::max(worst, std::abs(u[q](i, j, k) - Channel::exact(y)));
    });
  r.error = world_max(worst) / Channel::exact(0.5);
  r.force = ch.ib.total_force()[0];
  r.body =
      Channel::kG * ch.grid.cells[0] * ch.grid.cells[1] * ch.grid.cells[2] * ch.grid.cell_volume();
  return r;
}

// The steady states below take many small pressure solves: beyond 2 ranks on a 2-core machine
// each waits on descheduled ranks (6 s on 2 ranks, 29 s on 3), so they run on 1 and 2; the walls'
// rank independence is IbParallel's (1, 2 and 4 ranks, integration tests).
constexpr const char* kSteadyRanks = "a steady state, run on 1 and 2 ranks";

// The planes' steady flow against Poiseuille's at 20, 40 and 80 cells across the box (12, 24,
// 48 across the gap): the error (the kernel smears each wall over two cells: an O(h) shift of
// the effective gap; measured 0.199, 0.103, 0.053 of the peak, orders 0.95, 0.98) falls at
// first order (observed order printed, >= 0.9); the slip
// at the points below 1e-3 of the speed each step (the loop's tolerance 1e-4); at steady state
// the two walls take the whole box's body force (1e-3).
TEST(ImmersedBoundary, RigidPlanesMakePoiseuilleBetweenThemAtFirstOrder) {
  if (world_size() > 2) GTEST_SKIP() << kSteadyRanks;
  std::vector<double> errors;
  for (int ny : {20, 40, 80}) {
    const ChannelResult r = run_channel(ny);
    errors.push_back(r.error);
    EXPECT_LT(r.last.slip, 1e-3) << ny;
    EXPECT_NEAR(r.force, -r.body, 1e-3 * r.body) << ny;
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const double order = std::log2(errors[i - 1] / errors[i]);
    if (world_rank() == 0)
      printf("IB channel: error %.4g -> %.4g, order %.2f\n", errors[i - 1], errors[i], order);
    EXPECT_GE(order, 0.9);
  }
  EXPECT_LT(errors.back(), 0.06);  // 0.053: the walls act about 0.6 h inside the points
}

// The thesis's inner pass (one pressure iteration per forcing iteration, the last solve to the
// tolerance) reaches the same steady state (1e-6 of the peak) at 20 cells, and the forcing loop
// still converges every step.
TEST(ImmersedBoundary, TheThesisSinglePassReachesTheSameSteadyState) {
  if (world_size() > 2) GTEST_SKIP() << kSteadyRanks;
  const ChannelResult full = run_channel(20), single = run_channel(20, true);
  EXPECT_NEAR(single.error, full.error, 1e-6);
  EXPECT_LT(single.last.slip, 1e-3);
  if (world_rank() == 0)
    printf(
        "IB channel, 20 cells: pressure iterations over the run %ld (converged) vs %ld "
        "(single pass)\n",
        full.pressure_iterations, single.pressure_iterations);
}

}  // namespace
}  // namespace urosim::fluid
