// The reduced domain (thesis 4.3, "removing the unused blocks"): the block decomposition
// (fluid/decomposition.hpp), the ghost exchange between its patches (fluid/ghost_exchange.hpp)
// and both hypre back ends (fluid/linear_solver.hpp) on it, on whatever number of ranks ctest
// starts. Which cells and faces belong to the domain is worked out here from the block list
// alone, not taken from the decomposition's own predicates.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "common/error.hpp"
#include "discrete_modes.hpp"
#include "fluid/cell_field.hpp"
#include "fluid/decomposition.hpp"
#include "fluid/ghost_exchange.hpp"
#include "fluid/grid.hpp"
#include "fluid/linear_solver.hpp"
#include "fluid_mpi/world.hpp"

namespace urosim::fluid {
namespace {

using namespace testing_world;

using Blocks = std::vector<std::array<int, 3>>;

bool same_box(const Box& a, const Box& b) {
  return a.lo == b.lo && a.hi == b.hi;
}

/// A grid cut into blocks and the active ones, with the expectations derived from them.
struct Layout {
  std::array<int, 3> cells, block;
  std::array<bool, 3> periodic;
  Blocks active;

  int blocks(int d) const { return (cells[d] + block[d] - 1) / block[d]; }
  bool listed(int bi, int bj, int bk) const {
    return std::find(active.begin(), active.end(), std::array<int, 3>{bi, bj, bk}) != active.end();
  }
  /// Whether cell (i, j, k), wrapped across periodic faces, lies in an active block.
  bool cell_active(int i, int j, int k) const {
    std::array<int, 3> c{i, j, k};
    for (int d = 0; d < 3; ++d) {
      if (periodic[d])
        c[d] = ((c[d] % cells[d]) + cells[d]) % cells[d];
      else if (c[d] < 0 || c[d] >= cells[d])
        return false;
    }
    return listed(c[0] / block[0], c[1] / block[1], c[2] / block[2]);
  }
  /// The face of direction d at (i, j, k): the lower face of an active cell, or the upper face
  /// of an active cell whose upper neighbour is not active.
  bool face_active(int d, int i, int j, int k) const {
    std::array<int, 3> below{i, j, k};
    below[d] -= 1;
    const bool here = cell_active(i, j, k), under = cell_active(below[0], below[1], below[2]);
    return here || (under && !here);
  }
  /// The active blocks' boxes in lexicographic block order (x fastest), each once.
  std::vector<Box> boxes() const {
    std::vector<Box> out;
    for (int bk = 0; bk < blocks(2); ++bk)
      for (int bj = 0; bj < blocks(1); ++bj)
        for (int bi = 0; bi < blocks(0); ++bi)
          if (listed(bi, bj, bk)) {
            const std::array<int, 3> b{bi, bj, bk};
            Box box;
            for (int d = 0; d < 3; ++d) {
              box.lo[d] = b[d] * block[d];
              box.hi[d] = std::min(cells[d], box.lo[d] + block[d]);
            }
            out.push_back(box);
          }
    return out;
  }
  Decomposition make() const {
    return Decomposition(MPI_COMM_WORLD, cells, periodic, block, active);
  }
};

// An L in x-y through all of z (the blocks of column x = 0 and row y = 0), listed backwards and
// with one block twice: the decomposition orders them and keeps each once.
Blocks l_shape(int nx, int ny, int nz) {
  Blocks b;
  for (int k = nz - 1; k >= 0; --k)
    for (int j = ny - 1; j >= 0; --j)
      for (int i = nx - 1; i >= 0; --i)
        if (i == 0 || j == 0) b.push_back({i, j, k});
  b.push_back({0, 0, 0});
  return b;
}

// Every other block: face neighbours removed, edge and corner neighbours kept.
Blocks checkerboard(int nx, int ny, int nz) {
  Blocks b;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        if ((i + j + k) % 2 == 0) b.push_back({i, j, k});
  return b;
}

std::vector<Layout> layouts() {
  return {
      // 4 x 3 x 3 blocks of 5 x 4 x 3 cells.
      {{20, 12, 9}, {5, 4, 3}, {true, false, true}, l_shape(4, 3, 3)},
      {{20, 12, 9}, {5, 4, 3}, {false, true, false}, checkerboard(4, 3, 3)},
      // Thinner last blocks: 5 x 3 x 4 blocks, the last of x 2 cells, of z 2.
      {{22, 12, 11}, {5, 4, 3}, {false, false, true}, l_shape(5, 3, 4)},
  };
}

TEST(ReducedDomain, EveryActiveBlockIsOnePatchOfOneRank) {
  for (const Layout& lay : layouts()) {
    const Decomposition dec = lay.make();
    SCOPED_TRACE(testing::Message()
                 << lay.cells[0] << " x " << lay.cells[1] << " x " << lay.cells[2]
                 << " cells, periodic " << lay.periodic[0] << lay.periodic[1] << lay.periodic[2]);
    EXPECT_TRUE(dec.reduced());
    EXPECT_EQ(dec.cells(), lay.cells);
    EXPECT_EQ(dec.dims(), (std::array<int, 3>{0, 0, 0}));
    const std::vector<Box> expected = lay.boxes();
    ASSERT_GE(expected.size(), 8u);
    const auto& all = dec.all_patches();
    ASSERT_EQ(all.size(), expected.size());
    long cells = 0, largest = 0;
    for (std::size_t p = 0; p < all.size(); ++p) {
      EXPECT_TRUE(same_box(all[p], expected[p])) << "patch " << p;
      cells += expected[p].num_cells();
      largest = std::max(largest, expected[p].num_cells());
    }
    EXPECT_EQ(dec.active_cells(), cells);
    // Owners: valid, non-decreasing in patch order, every rank one at least, balanced to within
    // a block of the mean.
    std::vector<long> per_rank(dec.size(), 0);
    std::vector<Box> mine;
    for (std::size_t p = 0; p < all.size(); ++p) {
      const int o = dec.owner(p);
      ASSERT_GE(o, 0);
      ASSERT_LT(o, dec.size());
      if (p > 0) {
        EXPECT_GE(o, dec.owner(p - 1)) << "patch " << p;
      }
      per_rank[o] += all[p].num_cells();
      if (o == dec.rank()) mine.push_back(all[p]);
    }
    const double mean = static_cast<double>(cells) / dec.size();
    for (int r = 0; r < dec.size(); ++r) {
      EXPECT_GT(per_rank[r], 0) << "rank " << r;
      EXPECT_LE(std::abs(per_rank[r] - mean), static_cast<double>(largest)) << "rank " << r;
    }
    ASSERT_EQ(dec.patches().size(), mine.size());
    for (std::size_t p = 0; p < mine.size(); ++p)
      EXPECT_TRUE(same_box(dec.patches()[p], mine[p])) << "local patch " << p;

    // active(): the active blocks, wrapped across periodic faces, nothing beyond a wall.
    const int m = 7;  // reach beyond the grid: more than a block
    long wrong = 0, on = 0;
    for (int k = -m; k < lay.cells[2] + m; ++k)
      for (int j = -m; j < lay.cells[1] + m; ++j)
        for (int i = -m; i < lay.cells[0] + m; ++i) {
          const bool want = lay.cell_active(i, j, k);
          wrong += dec.active(i, j, k) != want;
          on += want && i >= 0 && i < lay.cells[0] && j >= 0 && j < lay.cells[1] && k >= 0 &&
                k < lay.cells[2];
        }
    EXPECT_EQ(wrong, 0);
    EXPECT_EQ(on, cells);
    // face_exists(), and every existing face in exactly one patch's face box.
    for (int d = 0; d < 3; ++d) {
      const std::vector<Box> faces = centred_boxes(dec, face_centring(d), /*all=*/true);
      ASSERT_EQ(faces.size(), all.size());
      std::array<int, 3> extent = lay.cells;
      if (!lay.periodic[d]) extent[d] += 1;
      long wrong_exists = 0, wrong_owners = 0;
      for (int k = -m; k < lay.cells[2] + m; ++k)
        for (int j = -m; j < lay.cells[1] + m; ++j)
          for (int i = -m; i < lay.cells[0] + m; ++i) {
            const bool want = lay.face_active(d, i, j, k);
            wrong_exists += dec.face_exists(d, i, j, k) != want;
            const std::array<int, 3> at{i, j, k};
            bool inside = true;
            for (int e = 0; e < 3; ++e)
              inside = inside && at[e] >= 0 && at[e] < extent[e];
            if (!inside) continue;
            int owners = 0;
            for (const Box& f : faces)
              owners += f.contains(i, j, k);
            wrong_owners += owners != (want ? 1 : 0);
          }
      EXPECT_EQ(wrong_exists, 0) << "direction " << d;
      EXPECT_EQ(wrong_owners, 0) << "direction " << d;
    }
  }
}

/// The message of the InputError that f throws, or "" (with a failure) when it throws none.
template <typename F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(ReducedDomain, RejectsBadBlocks) {
  const std::array<int, 3> cells{20, 12, 9}, block{5, 4, 3};
  const std::array<bool, 3> walls{false, false, false};
  Blocks all = checkerboard(4, 3, 3);
  for (const std::array<int, 3>& outside :
       {std::array<int, 3>{4, 0, 0}, {0, 3, 0}, {0, 0, 3}, {-1, 0, 0}}) {
    Blocks bad = all;
    bad.push_back(outside);
    const std::string e =
        input_error([&] { Decomposition(MPI_COMM_WORLD, cells, walls, block, bad); });
    EXPECT_TRUE(contains(e, "fluid.grid.blocks: block (" + std::to_string(outside[0]) + ", " +
                                std::to_string(outside[1]) + ", " + std::to_string(outside[2]) +
                                ") lies outside the grid's 4 x 3 x 3 blocks"))
        << e;
  }
  // 21 cells in blocks of 5: a last block of 1 cell.
  std::string e = input_error([&] {
    Decomposition(MPI_COMM_WORLD, {21, 12, 9}, walls, block, all);
  });
  EXPECT_TRUE(contains(e, "fluid.grid.blocks.size: 5 cells in x leave a last block of 1")) << e;
  e = input_error([&] { Decomposition(MPI_COMM_WORLD, cells, walls, {5, 4, 1}, all); });
  EXPECT_TRUE(contains(e, "fluid.grid.blocks.size: 1 cells in z")) << e;
  e = input_error([&] { Decomposition(MPI_COMM_WORLD, cells, walls, block, Blocks{}); });
  EXPECT_TRUE(contains(e, "fluid.grid.blocks: no active block")) << e;
  if (world_size() > 1) {
    const Blocks few(all.begin(), all.begin() + (world_size() - 1));
    e = input_error([&] { Decomposition(MPI_COMM_WORLD, cells, walls, block, few); });
    EXPECT_TRUE(contains(e, "fluid.grid.blocks: " + std::to_string(world_size() - 1) +
                                " active blocks cannot be shared by " +
                                std::to_string(world_size()) + " ranks"))
        << e;
  }
}

// After the exchange every ghost that lies in the domain (an active cell, or an existing face,
// wrapped across periodic faces) holds its owner's value; every other ghost keeps its sentinel.
TEST(ReducedDomain, GhostExchangeFillsExactlyTheDomainsGhosts) {
  const double sentinel = -0.5;
  for (const Layout& lay : layouts()) {
    const Decomposition dec = lay.make();
    auto code = [&](int i, int j, int k) {
      std::array<int, 3> c{i, j, k};
      for (int d = 0; d < 3; ++d)
        if (lay.periodic[d]) c[d] = ((c[d] % lay.cells[d]) + lay.cells[d]) % lay.cells[d];
      return 1.0 + c[0] + 100.0 * c[1] + 10000.0 * c[2];
    };
    for (Centring c : {Centring::kCell, Centring::kFaceX, Centring::kFaceY, Centring::kFaceZ})
      for (int ghosts : {1, 2}) {
        const int fd = static_cast<int>(c);
        SCOPED_TRACE(testing::Message()
                     << lay.cells[0] << " x " << lay.cells[1] << " x " << lay.cells[2]
                     << " cells, centring " << fd << ", " << ghosts << " ghosts");
        PatchField f(centred_boxes(dec, c), ghosts);
        ASSERT_EQ(f.size(), dec.patches().size());
        for (CellField& p : f)
          std::fill(p.data().begin(), p.data().end(), sentinel);
        assign(f, code);
        const GhostExchange exchange(dec, c, ghosts);
        exchange.fill(f);
        long interior_wrong = 0, predicate_wrong = 0, filled = 0, filled_wrong = 0, kept = 0,
             kept_wrong = 0;
        for (const CellField& p : f)
          for_each_cell(p.grown(), [&](int i, int j, int k) {
            const double v = p(i, j, k);
            if (p.box().contains(i, j, k)) {
              interior_wrong += v != code(i, j, k);
              return;
            }
            const bool in_domain = fd < 0 ? lay.cell_active(i, j, k) : lay.face_active(fd, i, j, k);
            predicate_wrong +=
                in_domain != (fd < 0 ? dec.active(i, j, k) : dec.face_exists(fd, i, j, k));
            if (in_domain) {
              ++filled;
              filled_wrong += v != code(i, j, k);
            } else {
              ++kept;
              kept_wrong += v != sentinel;
            }
          });
        EXPECT_EQ(interior_wrong, 0);
        EXPECT_EQ(predicate_wrong, 0);
        EXPECT_EQ(filled_wrong, 0);
        EXPECT_EQ(kept_wrong, 0);
        EXPECT_GT(world_sum(filled), 0);
        EXPECT_GT(world_sum(kept), 0);
      }
  }
}

// ---- the solvers ------------------------------------------------------------------------------

using modes::Axis;
using modes::Mode;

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

std::vector<SolverMethod> methods() {
  std::vector<SolverMethod> m{SolverMethod::kPfmgPcg};
  if (boomeramg_built()) m.push_back(SolverMethod::kBoomerAmgPcg);
  return m;
}

const char* name(SolverMethod m) {
  return m == SolverMethod::kPfmgPcg ? "pfmg_pcg" : "boomeramg_pcg";
}

/// Every rank's values of f in one global array of the grid (x fastest), zero where no patch is.
std::vector<double> gather(const PatchField& f, const std::array<int, 3>& cells) {
  const std::size_t n = static_cast<std::size_t>(cells[0]) * cells[1] * cells[2];
  std::vector<double> mine(n, 0.0), all(n, 0.0);
  for_each_value(f, [&](int i, int j, int k, double v) {
    mine[(static_cast<std::size_t>(k) * cells[1] + j) * cells[0] + i] = v;
  });
  MPI_Allreduce(mine.data(), all.data(), static_cast<int>(n), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return all;
}

struct Solved {
  std::vector<double> x;  // gathered
  double max_error = 0;   // against the exact discrete solution
  SolveResult result;
  bool singular = false;
};

/// Solves -Lap_h x = -lambda u on the decomposition's patches (a reduced one: only its active
/// cells are rows) and compares with u.
Solved solve(const Decomposition& dec, SolverMethod method, const StencilProblem& problem,
             const std::function<double(int, int, int)>& u, double lambda) {
  auto solver = make_linear_solver(method, dec, dec.patches(), problem,
                                   {.tolerance = 1e-12, .max_iterations = 500});
  PatchField rhs(dec.patches(), 1), x(dec.patches(), 1);
  assign(rhs, [&](int i, int j, int k) { return -lambda * u(i, j, k); });
  Solved s;
  s.result = solver->solve(rhs, x);
  s.singular = solver->singular();
  double err = 0;
  for_each_value(
      x, [&](int i, int j, int k, double v) { err = std::max(err, std::abs(v - u(i, j, k))); });
  s.max_error = world_max(err);
  s.x = gather(x, dec.cells());
  return s;
}

StencilProblem problem_of(const std::array<Axis, 3>& ax, const std::array<int, 3>& extent) {
  StencilProblem p;
  p.extent = {{0, 0, 0}, extent};
  p.spacing = {ax[0].h(), ax[1].h(), ax[2].h()};
  p.ghost = [ax](int f, int, int, int) { return ax[f / 2].rule(); };
  return p;
}

// Every block active is the whole box in other patches: the same rhs gives the same solution,
// cell by cell, as the whole-box decomposition's (and both the exact discrete one).
TEST(ReducedDomain, AllBlocksActiveMatchTheWholeBox) {
  const std::array<std::array<Axis, 3>, 2> cases{{
      {Axis{16, 1.0, Mode::kNeumann, 1}, Axis{12, 1.0, Mode::kPeriodic, 1},
       Axis{8, 2.0, Mode::kDirichlet, 1}},
      // All Neumann with equal spacings: PFMG-CG on a singular system with unequal ones can
      // stop early (HYPRE_ERROR_CONV), whole box or not, which is not what this test is about.
      {Axis{16, 1.0, Mode::kNeumann, 1}, Axis{12, 0.75, Mode::kNeumann, 2},
       Axis{8, 0.5, Mode::kNeumann, 1}},
  }};
  for (const auto& ax : cases) {
    const std::array<int, 3> cells{ax[0].cells, ax[1].cells, ax[2].cells};
    const std::array<bool, 3> periodic{ax[0].mode == Mode::kPeriodic, ax[1].mode == Mode::kPeriodic,
                                       ax[2].mode == Mode::kPeriodic};
    const std::array<int, 3> block{4, 4, 4};
    Blocks every;
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 4; ++i)
          every.push_back({i, j, k});
    const Decomposition whole(MPI_COMM_WORLD, cells, periodic);
    const Decomposition blocks(MPI_COMM_WORLD, cells, periodic, block, every);
    ASSERT_EQ(blocks.all_patches().size(), 24u);
    EXPECT_EQ(blocks.active_cells(), whole.active_cells());
    auto u = [&](int i, int j, int k) { return ax[0].value(i) * ax[1].value(j) * ax[2].value(k); };
    const double lambda = ax[0].lambda() + ax[1].lambda() + ax[2].lambda();
    StencilProblem plain = problem_of(ax, cells);
    StencilProblem reduced = plain;
    reduced.exists = [&blocks](int i, int j, int k) { return blocks.active(i, j, k); };
    for (SolverMethod method : methods()) {
      SCOPED_TRACE(name(method));
      const Solved a = solve(whole, method, plain, u, lambda);
      const Solved b = solve(blocks, method, reduced, u, lambda);
      EXPECT_EQ(a.singular, ax[2].mode != Mode::kDirichlet);
      EXPECT_EQ(b.singular, a.singular);
      EXPECT_LT(a.max_error, 1e-9);
      EXPECT_LT(b.max_error, 1e-9);
      EXPECT_LT(b.result.relative_residual, 1e-12);
      double diff = 0;
      for (std::size_t n = 0; n < a.x.size(); ++n)
        diff = std::max(diff, std::abs(a.x[n] - b.x[n]));
      EXPECT_LT(diff, 1e-10);
    }
  }
}

// The lower half of the blocks in y: the removed upper half is a zero-gradient (Neumann) ghost,
// so cos(pi m y / (Ly / 2)) on the half is an exact eigenfunction there. All Neumann (singular,
// and a Dirichlet rule on the grid's upper y face, which no active row touches, changes
// nothing), and with Dirichlet faces in z and periodic x (not singular).
TEST(ReducedDomain, LowerHalfExactDiscreteSolution) {
  struct Case {
    std::array<Axis, 3> ax;  // y: the domain's 8 cells of the grid's 16, and its length
    bool singular;
  };
  const std::array<Case, 2> cases{{
      // Equal spacings for the singular case (see AllBlocksActiveMatchTheWholeBox).
      {{Axis{12, 1.0, Mode::kNeumann, 1}, Axis{8, 8.0 / 12, Mode::kNeumann, 1},
        Axis{8, 8.0 / 12, Mode::kNeumann, 1}},
       true},
      {{Axis{12, 1.0, Mode::kPeriodic, 1}, Axis{8, 0.75, Mode::kNeumann, 2},
        Axis{8, 2.0, Mode::kDirichlet, 1}},
       false},
  }};
  for (const Case& c : cases) {
    const auto& ax = c.ax;
    const std::array<int, 3> cells{12, 16, 8};
    Layout lay{cells, {4, 4, 4}, {ax[0].mode == Mode::kPeriodic, false, false}, {}};
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 3; ++i)
          lay.active.push_back({i, j, k});
    const Decomposition dec = lay.make();
    ASSERT_EQ(dec.active_cells(), 12L * 8 * 8);
    StencilProblem problem = problem_of(ax, cells);
    problem.ghost = [ax](int f, int, int, int) {
      return f == 3 ? GhostRule::kDirichlet : ax[f / 2].rule();
    };
    problem.exists = [&dec](int i, int j, int k) { return dec.active(i, j, k); };
    auto u = [&](int i, int j, int k) { return ax[0].value(i) * ax[1].value(j) * ax[2].value(k); };
    const double lambda = ax[0].lambda() + ax[1].lambda() + ax[2].lambda();
    for (SolverMethod method : methods()) {
      SCOPED_TRACE(testing::Message() << name(method) << (c.singular ? ", singular" : ""));
      const Solved s = solve(dec, method, problem, u, lambda);
      EXPECT_EQ(s.singular, c.singular);
      EXPECT_LT(s.max_error, 1e-9);
      EXPECT_LT(s.result.relative_residual, 1e-12);
      EXPECT_LT(s.result.iterations, 200);
    }
  }
}

// An L-shaped domain (no closed form): both back ends solve the same system, and the gathered
// solution satisfies the 7-point equations written out here (a removed neighbour or a wall in
// x, y the row's own value, a Dirichlet face in z minus it) to the solver's tolerance.
TEST(ReducedDomain, LShapeSatisfiesTheDiscreteEquations) {
  const Layout lay{{20, 12, 9}, {5, 4, 3}, {false, false, false}, l_shape(4, 3, 3)};
  const Decomposition dec = lay.make();
  const auto& n = lay.cells;
  const std::array<double, 3> h{1.0 / 20, 0.7 / 12, 0.9 / 9};
  StencilProblem problem;
  problem.extent = {{0, 0, 0}, n};
  problem.spacing = h;
  problem.ghost = [](int f, int, int, int) {
    return f / 2 == 2 ? GhostRule::kDirichlet : GhostRule::kNeumann;
  };
  problem.exists = [&dec](int i, int j, int k) { return dec.active(i, j, k); };
  auto b_at = [&](int i, int j, int k) {
    const double x = (i + 0.5) * h[0], y = (j + 0.5) * h[1], z = (k + 0.5) * h[2];
    return std::sin(3 * x + 1) * std::cos(2 * y) + std::exp(z) * x * y;
  };
  PatchField b(dec.patches(), 1);
  assign(b, b_at);
  std::vector<std::vector<double>> solutions;
  for (SolverMethod method : methods()) {
    SCOPED_TRACE(name(method));
    auto solver = make_linear_solver(method, dec, dec.patches(), problem,
                                     {.tolerance = 1e-12, .max_iterations = 500});
    EXPECT_FALSE(solver->singular());
    PatchField x(dec.patches(), 1);
    EXPECT_LT(solver->solve(b, x).relative_residual, 1e-12);
    const std::vector<double> g = gather(x, n);
    auto at = [&](int i, int j, int k) {
      return g[(static_cast<std::size_t>(k) * n[1] + j) * n[0] + i];
    };
    double worst = 0, size = 0, scale = 0;
    for_each_cell(problem.extent, [&](int i, int j, int k) {
      if (!lay.cell_active(i, j, k)) return;
      const double self = at(i, j, k);
      double lap = 0;
      for (int d = 0; d < 3; ++d)
        for (int side = -1; side <= 1; side += 2) {
          std::array<int, 3> c{i, j, k};
          c[d] += side;
          double other = self;  // a removed block or a wall: zero gradient
          if (c[d] < 0 || c[d] >= n[d]) {
            if (d == 2) other = -self;  // Dirichlet 0 on the face
          } else if (lay.cell_active(c[0], c[1], c[2])) {
            other = at(c[0], c[1], c[2]);
          }
          lap += (other - self) / (h[d] * h[d]);
        }
      worst = std::max(worst, std::abs(-lap - b_at(i, j, k)));
      size = std::max(size, std::abs(self));
      scale = std::max(scale, std::abs(b_at(i, j, k)));
    });
    EXPECT_GT(size, 1e-3);  // a solution worth checking
    EXPECT_LT(worst, 1e-9 * scale);
    solutions.push_back(g);
  }
  if (solutions.size() == 2) {
    double diff = 0;
    for (std::size_t c = 0; c < solutions[0].size(); ++c)
      diff = std::max(diff, std::abs(solutions[0][c] - solutions[1][c]));
    EXPECT_LT(diff, 1e-9);
  }
}

// A tube of small blocks winding through the box, all-Neumann (singular) or with Dirichlet ends:
// PFMG-CG converges with red-black relaxation and agrees with BoomerAMG-CG. Coarsened to
// hypre's own depth (past the blocks' size), red-black broke CG down on two of these, and on
// 8^3 blocks, singular, CG stopped at once "converged", the solution off by its whole size.
TEST(ReducedDomain, RedBlackOnSmallBlocks) {
  for (const int bs : {2, 4, 8})
    for (const bool dirichlet : {false, true}) {
      SCOPED_TRACE(::testing::Message()
                   << bs << "^3 blocks, " << (dirichlet ? "Dirichlet" : "singular"));
      // 4 x 8 x 16 blocks, the tube's 78 of them.
      const std::array<int, 3> cells{4 * bs, 8 * bs, 16 * bs};
      Blocks tube;
      for (int k = 0; k < 16; ++k)
        for (int j = 0; j < 8; ++j)
          for (int i = 0; i < 4; ++i) {
            const double centre = 4 + 2.5 * std::sin((k + 0.5) / 5);
            if ((i - 1.5) * (i - 1.5) + (j + 0.5 - centre) * (j + 0.5 - centre) < 1.5625)
              tube.push_back({i, j, k});
          }
      const Decomposition dec(MPI_COMM_WORLD, cells, {false, false, false}, {bs, bs, bs}, tube);
      StencilProblem problem;
      problem.extent = {{0, 0, 0}, cells};
      problem.spacing = {0.01, 0.01, 0.02};
      problem.ghost = [dirichlet](int f, int, int, int) {
        return dirichlet && f / 2 == 2 ? GhostRule::kDirichlet : GhostRule::kNeumann;
      };
      problem.exists = [&dec](int i, int j, int k) { return dec.active(i, j, k); };
      PatchField b(dec.patches(), 1);
      assign(b, [bs](int i, int j, int k) {
        return std::sin((0.8 * i + 1.6 * j) / bs) + 0.08 * k / bs;
      });
      std::vector<std::vector<double>> solutions;
      for (SolverMethod method : methods()) {
        auto solver = make_linear_solver(method, dec, dec.patches(), problem,
                                         {.tolerance = 1e-10, .max_iterations = 300});
        EXPECT_EQ(solver->singular(), !dirichlet);
        PatchField x(dec.patches(), 1), rhs = b;
        const SolveResult r = solver->solve(rhs, x);
        EXPECT_GT(r.iterations, 0) << name(method);
        EXPECT_LT(r.iterations, 300) << name(method);
        EXPECT_LT(r.relative_residual, 1e-10) << name(method);
        solutions.push_back(gather(x, cells));
      }
      if (solutions.size() < 2) continue;
      double diff = 0, size = 0;
      for (std::size_t c = 0; c < solutions[0].size(); ++c) {
        diff = std::max(diff, std::abs(solutions[0][c] - solutions[1][c]));
        size = std::max(size, std::abs(solutions[1][c]));
      }
      EXPECT_GT(size, 1e-3);
      // Both at 1e-10 relative; the solutions' gap is the condition number's share of it.
      EXPECT_LT(diff, 1e-6 * size);
    }
}

}  // namespace
}  // namespace urosim::fluid
