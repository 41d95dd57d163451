// The immersed boundary's kernels (fluid/delta_kernel.hpp) and transfers (fluid/ib_transfer.hpp),
// on whatever number of ranks ctest starts (issue 5, test 4: partition of unity and first moments
// of each kernel; D and I adjoint; the spread total equals the points' total; the same on any
// number of ranks).
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "common/error.hpp"
#include "fluid/decomposition.hpp"
#include "fluid/delta_kernel.hpp"
#include "fluid/ghost_exchange.hpp"
#include "fluid/grid.hpp"
#include "fluid/ib_transfer.hpp"
#include "fluid_mpi/world.hpp"

namespace urosim::fluid {
namespace {

using namespace testing_world;

constexpr DeltaKernel kKernels[] = {DeltaKernel::kRoma3, DeltaKernel::kPeskin4,
                                    DeltaKernel::kPeskin4Cosine};

// Sums over the grid points j a kernel reaches from r (every integer within its half-width).
template <typename F>
double over_points(DeltaKernel k, double r, F&& f) {
  double sum = 0;
  for (int j = static_cast<int>(std::floor(r)) - 3; j <= static_cast<int>(std::floor(r)) + 3; ++j)
    sum += f(j, delta_phi(k, j - r));
  return sum;
}

// Partition of unity for every shift, to round-off; the first moment zero for the kernels that
// claim it (roma_3, peskin_4) and at most 0.0211 for the cosine one (its documented defect, the
// largest near shifts 0.21 and 0.79); sum phi^2 = 1/2 (roma_3) and 3/8 (peskin_4); the even and odd
// points' sums 1/2 each for the 4-point kernels.
TEST(DeltaKernel, MomentsOverEveryShift) {
  for (DeltaKernel k : kKernels) {
    double worst_first = 0;
    for (int n = 0; n <= 200; ++n) {
      const double r = n / 200.0 + 0.37;
      EXPECT_NEAR(over_points(k, r, [](int, double p) { return p; }), 1.0, 1e-14);
      const double first = over_points(k, r, [r](int j, double p) { return (j - r) * p; });
      worst_first = std::max(worst_first, std::abs(first));
      const double squares = over_points(k, r, [](int, double p) { return p * p; });
      if (k == DeltaKernel::kRoma3) {
        EXPECT_NEAR(squares, 0.5, 1e-14);
      } else {
        if (k == DeltaKernel::kPeskin4) {
          EXPECT_NEAR(squares, 0.375, 1e-14);
        }
        EXPECT_NEAR(over_points(k, r, [](int j, double p) { return j % 2 == 0 ? p : 0.0; }), 0.5,
                    1e-14);
      }
    }
    if (k == DeltaKernel::kPeskin4Cosine) {
      EXPECT_GT(worst_first, 0.020);
      EXPECT_LT(worst_first, 0.0211);
    } else {
      EXPECT_LT(worst_first, 1e-14);
    }
    EXPECT_EQ(delta_phi(k, delta_half_width(k)), 0.0);
  }
  EXPECT_EQ(delta_kernel("peskin_4"), DeltaKernel::kPeskin4);
  EXPECT_THROW(delta_kernel("peskin4"), InputError);
}

// A smooth deterministic value for every face of component c (global indices), so that every
// rank count holds the same field.
double value_at(int c, int i, int j, int k) {
  return std::sin(0.7 * i + 1.3 * c) + std::cos(0.4 * j - 0.2 * k) + 0.05 * (c + 1) * k;
}

struct Scene {
  Grid grid;
  Decomposition dec;
  IbTransfer transfer;
  std::array<PatchField, 3> u, f;
  Scene(DeltaKernel kernel, std::array<bool, 3> periodic)
      : grid{{12, 10, 9}, {0, 0, 0}, {1.2, 0.5, 0.9}, periodic},
        dec(MPI_COMM_WORLD, grid.cells, grid.periodic),
        transfer(grid, dec, kernel) {
    for (int c = 0; c < 3; ++c) {
      u[c] = PatchField(centred_boxes(dec, face_centring(c)), delta_ghosts(kernel));
      f[c] = PatchField(centred_boxes(dec, face_centring(c)), delta_ghosts(kernel));
      for (CellField& p : u[c])
        for_each_cell(p.box(), [&](int i, int j, int k) { p(i, j, k) = value_at(c, i, j, k); });
      GhostExchange(dec, face_centring(c), delta_ghosts(kernel)).fill(u[c]);
    }
  }
};

// Points spread over the whole box, near its faces too (the truncated kernels), each held by the
// rank whose cells hold it; the same list on every rank, so that any rank count sees them all.
std::vector<IbPoint> all_points(const Grid& g) {
  std::vector<IbPoint> out;
  for (int n = 0; n < 97; ++n) {
    const double a = std::fmod(0.6180339887 * n, 1.0), b = std::fmod(0.7548776662 * n, 1.0),
                 c = std::fmod(0.5698402910 * n, 1.0);
    out.push_back({{g.lower[0] + (0.001 + 0.998 * a) * (g.upper[0] - g.lower[0]),
                    g.lower[1] + (0.001 + 0.998 * b) * (g.upper[1] - g.lower[1]),
                    g.lower[2] + (0.001 + 0.998 * c) * (g.upper[2] - g.lower[2])},
                   1e-3 * (1 + n % 5)});
  }
  return out;
}

std::vector<std::array<double, 3>> forces(std::size_t n) {
  std::vector<std::array<double, 3>> out(n);
  for (std::size_t k = 0; k < n; ++k)
    out[k] = {std::sin(1.0 + k), std::cos(2.0 * k), 0.5 - std::fmod(0.37 * k, 1.0)};
  return out;
}

class IbTransferKernels
    : public ::testing::TestWithParam<std::tuple<DeltaKernel, std::array<bool, 3>>> {};

// sum_k W_k F_k . I(u)_k = sum_x u . D(F) dV over all ranks (1e-13 relative), and the spread
// total is the points' total component by component (1e-13): with truncated kernels at the
// walls and wrapped ones across the periodic faces.
TEST_P(IbTransferKernels, SpreadIsTheAdjointOfInterpolationAndConservesTheTotal) {
  const auto [kernel, periodic] = GetParam();
  Scene s(kernel, periodic);
  std::vector<IbPoint> mine;
  const auto points = all_points(s.grid);
  const auto all_forces = forces(points.size());
  std::vector<std::array<double, 3>> my_forces;
  for (std::size_t k = 0; k < points.size(); ++k)
    if (s.transfer.patch_of(points[k].x) >= 0) {
      mine.push_back(points[k]);
      my_forces.push_back(all_forces[k]);
    }
  EXPECT_EQ(world_sum(static_cast<double>(mine.size())), static_cast<double>(points.size()));
  std::vector<std::array<double, 3>> interpolated(mine.size());
  s.transfer.interpolate(s.u, mine, interpolated);
  s.transfer.spread(mine, my_forces, s.f);

  double on_points = 0, scale = 0;
  std::array<double, 3> point_total{}, grid_total{};
  for (std::size_t k = 0; k < mine.size(); ++k)
    for (int c = 0; c < 3; ++c) {
      on_points += mine[k].volume * my_forces[k][c] * interpolated[k][c];
      scale += std::abs(mine[k].volume * my_forces[k][c] * interpolated[k][c]);
      point_total[c] += mine[k].volume * my_forces[k][c];
    }
  const double dv = s.grid.cell_volume();
  double on_grid = 0;
  for (int c = 0; c < 3; ++c)
    for (std::size_t q = 0; q < s.f[c].size(); ++q)
      for_each_cell(s.f[c][q].box(), [&](int i, int j, int k) {
        on_grid += s.u[c][q](i, j, k) * s.f[c][q](i, j, k) * dv;
        grid_total[c] += s.f[c][q](i, j, k) * dv;
      });
  on_points = world_sum(on_points);
  scale = world_sum(scale);
  EXPECT_NEAR(world_sum(on_grid), on_points, 1e-13 * scale);
  for (int c = 0; c < 3; ++c) {
    const double want = world_sum(point_total[c]);
    EXPECT_NEAR(world_sum(grid_total[c]), want, 1e-13 * std::abs(want) + 1e-18) << c;
  }
}

INSTANTIATE_TEST_SUITE_P(
    IbTransfer, IbTransferKernels,
    ::testing::Combine(::testing::ValuesIn(kKernels),
                       ::testing::Values(std::array<bool, 3>{false, false, false},
                                         std::array<bool, 3>{true, false, true})));

// Half distribution: each point with a normal into its wall spreads to the grid points on the
// wall's side of its tangent plane only, and the spread total is still the points' (1e-13):
// nothing lands where (x - X) . n < 0, for every kernel, with truncated and wrapped kernels;
// a kernel a box face cuts off from the wall's side (never a wall's point: its kernel straddles
// the wall) spreads in full.
TEST_P(IbTransferKernels, HalfDistributionSpreadsToTheWallsSideAndConservesTheTotal) {
  const auto [kernel, periodic] = GetParam();
  Scene s(kernel, periodic);
  auto points = all_points(s.grid);
  const auto all_forces = forces(points.size());
  std::vector<IbPoint> mine;
  std::vector<std::array<double, 3>> my_forces;
  for (std::size_t k = 0; k < points.size(); ++k) {
    // A unit normal that turns from point to point, off every grid axis.
    const double t = 0.9 * k, z = std::cos(1.7 * k);
    const double r = std::sqrt(1 - z * z);
    points[k].into_wall = {r * std::cos(t), r * std::sin(t), z};
    if (s.transfer.patch_of(points[k].x) >= 0) {
      mine.push_back(points[k]);
      my_forces.push_back(all_forces[k]);
    }
  }
  std::array<double, 3> point_total{}, grid_total{};
  for (std::size_t k = 0; k < mine.size(); ++k)
    for (int c = 0; c < 3; ++c)
      point_total[c] += mine[k].volume * my_forces[k][c];
  // One point at a time (every third: each spread is collective), so each grid point's share is
  // known to come from it.
  const double dv = s.grid.cell_volume();
  const int count = static_cast<int>(world_sum(static_cast<double>(mine.size())));
  long wrong_side = 0, spread_to = 0, full_off_a_face = 0, full_elsewhere = 0;
  for (std::size_t n = 0; n < points.size(); n += 3) {
    const IbPoint& p = points[n];
    std::array<long, 3> right{}, wrong{};  // per component: each has its own kernel
    const bool held = s.transfer.patch_of(p.x) >= 0;
    const std::vector<IbPoint> one = held ? std::vector<IbPoint>{p} : std::vector<IbPoint>{};
    const std::vector<std::array<double, 3>> f =
        held ? std::vector<std::array<double, 3>>{{1.0, 1.0, 1.0}}
             : std::vector<std::array<double, 3>>{};
    for (auto& field : s.f)
      std::fill(field.storage().begin(), field.storage().end(), 0.0);
    s.transfer.spread(one, f, s.f);
    for (int c = 0; c < 3; ++c)
      for (std::size_t q = 0; q < s.f[c].size(); ++q)
        for_each_cell(s.f[c][q].box(), [&](int i, int j, int k) {
          if (s.f[c][q](i, j, k) == 0) return;
          ++spread_to;
          const std::array<int, 3> idx{i, j, k};
          double side = 0;
          for (int d = 0; d < 3; ++d) {
            double x = s.grid.lower[d] + (idx[d] + (d == c ? 0.0 : 0.5)) * s.grid.h(d) - p.x[d];
            const double length = s.grid.upper[d] - s.grid.lower[d];
            if (s.grid.periodic[d]) x -= length * std::round(x / length);  // the nearest image
            side += x * p.into_wall[d];
          }
          ++(side < -1e-12 ? wrong[c] : right[c]);
        });
    for (int c = 0; c < 3; ++c) {
      if (right[c] > 0) wrong_side += wrong[c];
      if (right[c] > 0 || wrong[c] == 0) continue;
      // Nothing on the wall's side: only where a non-periodic face cuts the kernel.
      bool near_face = false;
      for (int d = 0; d < 3; ++d)
        near_face = near_face || (!s.grid.periodic[d] &&
                                  std::min(p.x[d] - s.grid.lower[d], s.grid.upper[d] - p.x[d]) <
                                      delta_half_width(kernel) * s.grid.h(d));
      ++(near_face ? full_off_a_face : full_elsewhere);
    }
  }
  EXPECT_EQ(world_sum(static_cast<double>(full_elsewhere)), 0.0);
  EXPECT_LT(world_sum(static_cast<double>(full_off_a_face)), 0.1 * points.size());
  EXPECT_EQ(count, static_cast<int>(points.size()));
  EXPECT_GT(world_sum(static_cast<double>(spread_to)), 0.0);
  EXPECT_EQ(world_sum(static_cast<double>(wrong_side)), 0.0);
  // All points at once: the totals.
  for (auto& field : s.f)
    std::fill(field.storage().begin(), field.storage().end(), 0.0);
  s.transfer.spread(mine, my_forces, s.f);
  for (int c = 0; c < 3; ++c)
    for (std::size_t q = 0; q < s.f[c].size(); ++q)
      for_each_cell(s.f[c][q].box(),
                    [&](int i, int j, int k) { grid_total[c] += s.f[c][q](i, j, k) * dv; });
  for (int c = 0; c < 3; ++c) {
    const double want = world_sum(point_total[c]);
    EXPECT_NEAR(world_sum(grid_total[c]), want, 1e-13 * std::abs(want) + 1e-18) << c;
  }
}

// Kernels with a zero first moment interpolate a linear field exactly wherever the kernel is
// whole, and so does a truncated one renormalised at a wall only to first order: checked in the
// interior (1e-13).
TEST(IbTransfer, ZeroFirstMomentKernelsInterpolateALinearFieldExactly) {
  for (DeltaKernel kernel : {DeltaKernel::kRoma3, DeltaKernel::kPeskin4}) {
    Scene s(kernel, {false, false, false});
    const auto linear = [&](int c, const std::array<double, 3>& x) {
      return 0.3 + (c + 1) * x[0] - 2 * x[1] + 0.5 * c * x[2];
    };
    for (int c = 0; c < 3; ++c)
      for (CellField& p : s.u[c])
        for_each_cell(p.grown(), [&](int i, int j, int k) {
          std::array<double, 3> x{s.grid.centre(0, i), s.grid.centre(1, j), s.grid.centre(2, k)};
          x[c] = s.grid.face(c, std::array<int, 3>{i, j, k}[c]);
          p(i, j, k) = linear(c, x);
        });
    std::vector<IbPoint> mine;
    for (const IbPoint& p : all_points(s.grid)) {
      bool inside = true;
      for (int d = 0; d < 3; ++d)
        inside = inside && p.x[d] > s.grid.lower[d] + 3 * s.grid.h(d) &&
                 p.x[d] < s.grid.upper[d] - 3 * s.grid.h(d);
      if (inside && s.transfer.patch_of(p.x) >= 0) mine.push_back(p);
    }
    std::vector<std::array<double, 3>> out(mine.size());
    s.transfer.interpolate(s.u, mine, out);
    for (std::size_t k = 0; k < mine.size(); ++k)
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(out[k][c], linear(c, mine[k].x), 1e-13);
  }
}

// The interpolated values of every point do not depend on how many ranks hold the grid: each
// rank's points, gathered, against a one-rank transfer on this rank alone (1e-14).
TEST(IbTransfer, SameValuesOnAnyNumberOfRanks) {
  Scene s(DeltaKernel::kPeskin4, {true, false, false});
  const auto points = all_points(s.grid);
  std::vector<double> mine(points.size() * 3, 0.0), all(points.size() * 3, 0.0);
  for (std::size_t k = 0; k < points.size(); ++k)
    if (s.transfer.patch_of(points[k].x) >= 0) {
      std::array<double, 3> v{};
      s.transfer.interpolate(s.u, std::span(&points[k], 1), std::span(&v, 1));
      for (int c = 0; c < 3; ++c)
        mine[3 * k + c] = v[c];
    }
  MPI_Allreduce(mine.data(), all.data(), static_cast<int>(mine.size()), MPI_DOUBLE, MPI_SUM,
                MPI_COMM_WORLD);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm one;
  MPI_Comm_split(MPI_COMM_WORLD, rank, 0, &one);
  {
    const Grid g = s.grid;
    const Decomposition dec(one, g.cells, g.periodic);
    const IbTransfer t(g, dec, DeltaKernel::kPeskin4);
    std::array<PatchField, 3> u;
    for (int c = 0; c < 3; ++c) {
      u[c] = PatchField(centred_boxes(dec, face_centring(c)), 2);
      for (CellField& p : u[c])
        for_each_cell(p.box(), [&](int i, int j, int k) { p(i, j, k) = value_at(c, i, j, k); });
      GhostExchange(dec, face_centring(c), 2).fill(u[c]);
    }
    std::vector<std::array<double, 3>> ref(points.size());
    t.interpolate(u, points, ref);
    for (std::size_t k = 0; k < points.size(); ++k)
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(all[3 * k + c], ref[k][c], 1e-14) << k << " " << c;
  }
  MPI_Comm_free(&one);
}

// A reduced domain keeps the blocks with x < 4 cells of an 8^3 grid: a point a cell from that
// cut reaches removed cells with a 4-point kernel and is refused, naming it; one three cells in
// is not (whole-box kernels near the cut are fine).
TEST(IbTransfer, AKernelReachingARemovedBlockIsAnErrorNamingThePoint) {
  std::vector<std::array<int, 3>> active;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 2; ++i)
      active.push_back({i, j, 0});
  const Grid g{{8, 8, 8}, {0, 0, 0}, {1, 1, 1}, {false, false, false}};
  const Decomposition dec(MPI_COMM_WORLD, g.cells, g.periodic, {2, 2, 8}, active);
  const IbTransfer t(g, dec, DeltaKernel::kPeskin4);
  std::array<PatchField, 3> u;
  for (int c = 0; c < 3; ++c)
    u[c] = PatchField(centred_boxes(dec, face_centring(c)), 2);
  const IbPoint near{{0.3125, 0.4, 0.5}, 1e-3}, inside{{0.125, 0.4, 0.5}, 1e-3};
  std::array<double, 3> out{};
  EXPECT_EQ(t.patch_of({0.55, 0.4, 0.5}), -1);  // in a removed block: nobody's
  if (t.patch_of(near.x) >= 0) {
    try {
      t.interpolate(u, std::span(&near, 1), std::span(&out, 1));
      ADD_FAILURE() << "no error";
    } catch (const RunError& e) {
      EXPECT_NE(std::string(e.what()).find("(0.3125, 0.4, 0.5) cm reaches a removed block"),
                std::string::npos)
          << e.what();
    }
  }
  if (t.patch_of(inside.x) >= 0) {
    EXPECT_NO_THROW(t.interpolate(u, std::span(&inside, 1), std::span(&out, 1)));
  }
  EXPECT_EQ(world_sum(static_cast<double>(t.patch_of(near.x) >= 0)), 1.0);
}

}  // namespace
}  // namespace urosim::fluid
