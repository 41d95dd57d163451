// A synthetic partner for the point router (issue 6: any number of ranks on either side): the
// fluid side owns slabs of an 8 x 4 x 4 grid of 1 cm cells, one per rank; the solid side holds
// 200 points, dealt round-robin over its ranks in descending id, and moves them 2.5 cm along x
// each round so that they cross slabs. Each fluid rank checks that it got exactly the points it
// owns, ascending by id, with their values; the force it returns, a function of the id and the
// position, must come back to the solid in its own order. Mode `outside` puts one point beyond
// the grid in round 1: both programs must fail, the solid naming the point.
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "common/error.hpp"
#include "coupler/point_router.hpp"

using namespace urosim;
using namespace urosim::coupler;

namespace {

constexpr long kPoints = 200;
constexpr int kRounds = 3;

std::array<double, 3> force_of(const RoutedPoint& p) {
  return {static_cast<double>(p.id) + p.x[0], 2.0 * static_cast<double>(p.id), -p.x[2]};
}

Ownership slabs(int ranks) {
  std::vector<OwnedBox> boxes;
  for (int r = 0; r < ranks; ++r)
    boxes.push_back({{8 * r / ranks, 0, 0}, {8 * (r + 1) / ranks, 4, 4}, r});
  return Ownership({0, 0, 0}, {1, 1, 1}, {8, 4, 4}, std::move(boxes));
}

bool run_fluid(const Partner& partner) {
  int rank = 0, ranks = 0;
  MPI_Comm_rank(partner.local(), &rank);
  MPI_Comm_size(partner.local(), &ranks);
  const Ownership own = slabs(ranks);
  send_ownership(partner, own);
  PointRouter router(partner);
  bool ok = true;
  for (int round = 0; round < kRounds; ++round) {
    const std::vector<RoutedPoint> points = router.receive_points();
    std::vector<std::array<double, 3>> forces;
    for (std::size_t k = 0; k < points.size(); ++k) {
      const RoutedPoint& p = points[k];
      const double id = static_cast<double>(p.id);
      ok = ok && own.owner(p.x) == rank && (k == 0 || points[k - 1].id < p.id) &&
           p.v == std::array<double, 3>{id, -id, 2 * id} && p.area == 0.01 * id &&
           p.f == std::array<double, 3>{3 * id, 0.5 * id, -id};
      forces.push_back(force_of(p));
    }
    long mine = static_cast<long>(points.size()), all = 0;
    MPI_Allreduce(&mine, &all, 1, MPI_LONG, MPI_SUM, partner.local());
    ok = ok && all == kPoints;
    router.send_forces(forces);
    if (rank == 0) std::printf("fluid: round %d: %ld points on %d rank(s)\n", round, all, ranks);
  }
  return ok;
}

bool run_solid(const Partner& partner, bool outside) {
  int rank = 0, ranks = 0;
  MPI_Comm_rank(partner.local(), &rank);
  MPI_Comm_size(partner.local(), &ranks);
  const Ownership own = receive_ownership(partner);
  PointRouter router(partner);
  bool ok = true;
  for (int round = 0; round < kRounds; ++round) {
    std::vector<RoutedPoint> points;
    for (long i = kPoints - 1; i >= 0; --i) {
      if (i % ranks != rank) continue;
      const double d = static_cast<double>(i);
      points.push_back({i,
                        {std::fmod(0.37 * d + 2.5 * round, 8.0), std::fmod(0.11 * d, 4.0),
                         std::fmod(0.23 * d, 4.0)},
                        {d, -d, 2 * d},
                        0.01 * d,
                        {3 * d, 0.5 * d, -d}});
    }
    if (outside && round == 1 && rank == ranks - 1) points.back().x[0] = 9.0;
    router.send_points(own, points);
    const std::vector<std::array<double, 3>> forces = router.receive_forces();
    for (std::size_t k = 0; k < points.size(); ++k)
      ok = ok && forces[k] == force_of(points[k]);
    if (rank == 0)
      std::printf("solid: round %d: forces back in order: %s\n", round, ok ? "yes" : "no");
  }
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  const std::string role = argc > 1 ? argv[1] : "", mode = argc > 2 ? argv[2] : "";
  int status = 0;
  try {
    const Partner partner(role == "solid" ? Role::kSolid : Role::kFluid, "router");
    const bool ok = role == "solid" ? run_solid(partner, mode == "outside") : run_fluid(partner);
    status = ok ? 0 : 1;
    if (!ok) std::fprintf(stderr, "%s: routing check failed\n", role.c_str());
  } catch (const RunError& e) {
    std::fprintf(stderr, "%s: error: %s\n", role.c_str(), e.what());
    status = 3;
  }
  MPI_Finalize();
  return status;
}
