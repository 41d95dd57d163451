#include "coupler/point_router.hpp"

#include <algorithm>
#include <numeric>

#include "common/error.hpp"

namespace urosim::coupler {

namespace {

constexpr int kTag = 5302;
constexpr int kPointValues = 15;  // id, x, v, area, f, mass, f_ref: ids exact below 2^53
constexpr int kOutside = -1;      // a count that says a solid point lies outside the fluid

int local_rank(const Partner& p) {
  int r = 0;
  MPI_Comm_rank(p.local(), &r);
  return r;
}

std::vector<int> displacements(const std::vector<int>& counts, int per_item) {
  std::vector<int> d(counts.size(), 0);
  for (std::size_t i = 1; i < counts.size(); ++i)
    d[i] = d[i - 1] + counts[i - 1] * per_item;
  return d;
}

std::vector<int> scaled(const std::vector<int>& counts, int per_item) {
  std::vector<int> s(counts);
  for (int& c : s)
    c *= per_item;
  return s;
}

// One all-to-all of doubles over the inter-communicator: `send` goes out by `out` items per
// remote rank, `in` items per remote rank come back.
std::vector<double> swap(const Partner& p, const std::vector<double>& send,
                         const std::vector<int>& out, const std::vector<int>& in, int per_item) {
  std::vector<double> received(static_cast<std::size_t>(std::accumulate(in.begin(), in.end(), 0)) *
                               per_item);
  const std::vector<int> so = scaled(out, per_item), si = scaled(in, per_item);
  MPI_Alltoallv(send.data(), so.data(), displacements(out, per_item).data(), MPI_DOUBLE,
                received.data(), si.data(), displacements(in, per_item).data(), MPI_DOUBLE,
                p.inter());
  return received;
}

}  // namespace

void send_ownership(const Partner& partner, const Ownership& o) {
  if (local_rank(partner) != 0) return;
  std::vector<double> grid(6);
  for (int d = 0; d < 3; ++d) {
    grid[d] = o.lower()[d];
    grid[3 + d] = o.spacing()[d];
  }
  std::vector<int> boxes{o.cells()[0], o.cells()[1], o.cells()[2]};
  for (const OwnedBox& b : o.boxes())
    boxes.insert(boxes.end(), {b.lo[0], b.lo[1], b.lo[2], b.hi[0], b.hi[1], b.hi[2], b.rank});
  MPI_Send(grid.data(), 6, MPI_DOUBLE, 0, kTag, partner.inter());
  MPI_Send(boxes.data(), static_cast<int>(boxes.size()), MPI_INT, 0, kTag, partner.inter());
}

Ownership receive_ownership(const Partner& partner) {
  std::vector<double> grid(6);
  int n = 0;
  std::vector<int> boxes;
  if (local_rank(partner) == 0) {
    MPI_Recv(grid.data(), 6, MPI_DOUBLE, 0, kTag, partner.inter(), MPI_STATUS_IGNORE);
    MPI_Status status;
    MPI_Probe(0, kTag, partner.inter(), &status);
    MPI_Get_count(&status, MPI_INT, &n);
    boxes.resize(static_cast<std::size_t>(n));
    MPI_Recv(boxes.data(), n, MPI_INT, 0, kTag, partner.inter(), MPI_STATUS_IGNORE);
  }
  MPI_Bcast(grid.data(), 6, MPI_DOUBLE, 0, partner.local());
  MPI_Bcast(&n, 1, MPI_INT, 0, partner.local());
  boxes.resize(static_cast<std::size_t>(n));
  MPI_Bcast(boxes.data(), n, MPI_INT, 0, partner.local());
  std::vector<OwnedBox> owned;
  for (std::size_t i = 3; i + 7 <= boxes.size(); i += 7)
    owned.push_back({{boxes[i], boxes[i + 1], boxes[i + 2]},
                     {boxes[i + 3], boxes[i + 4], boxes[i + 5]},
                     boxes[i + 6]});
  return Ownership({grid[0], grid[1], grid[2]}, {grid[3], grid[4], grid[5]},
                   {boxes[0], boxes[1], boxes[2]}, std::move(owned));
}

void PointRouter::send_points(const Ownership& fluid, const std::vector<RoutedPoint>& points) {
  const int ranks = partner_.partner_size();
  std::vector<int> owner(points.size());
  long outside = -1;
  for (std::size_t k = 0; k < points.size(); ++k) {
    owner[k] = fluid.owner(points[k].x);
    if (owner[k] < 0 || owner[k] >= ranks) {
      outside = static_cast<long>(k);
      break;
    }
  }
  // Every solid rank learns whether any point is outside, so all fail or none.
  int mine = outside >= 0, any = 0;
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, partner_.local());
  counts_.assign(static_cast<std::size_t>(ranks), any ? kOutside : 0);
  std::vector<int> none(static_cast<std::size_t>(ranks), 0);
  if (!any)
    for (const int r : owner)
      ++counts_[static_cast<std::size_t>(r)];
  MPI_Alltoall(counts_.data(), 1, MPI_INT, none.data(), 1, MPI_INT, partner_.inter());
  if (outside >= 0) {
    const RoutedPoint& p = points[static_cast<std::size_t>(outside)];
    throw RunError(cat("coupler: IB point ", p.id, " at (", p.x[0], ", ", p.x[1], ", ", p.x[2],
                       ") cm lies outside the fluid's cells or in a removed block"));
  }
  if (any) throw RunError("coupler: another solid rank's IB point lies outside the fluid's cells");
  // Grouped by owner, each group in the caller's order.
  order_.resize(points.size());
  std::iota(order_.begin(), order_.end(), 0);
  std::stable_sort(order_.begin(), order_.end(),
                   [&](std::size_t a, std::size_t b) { return owner[a] < owner[b]; });
  std::vector<double> send;
  send.reserve(points.size() * kPointValues);
  for (const std::size_t k : order_) {
    const RoutedPoint& p = points[k];
    send.insert(send.end(),
                {static_cast<double>(p.id), p.x[0], p.x[1], p.x[2], p.v[0], p.v[1], p.v[2], p.area,
                 p.f[0], p.f[1], p.f[2], p.mass, p.f_ref[0], p.f_ref[1], p.f_ref[2]});
  }
  swap(partner_, send, counts_, none, kPointValues);
}

std::vector<RoutedPoint> PointRouter::receive_points() {
  const int ranks = partner_.partner_size();
  const std::vector<int> none(static_cast<std::size_t>(ranks), 0);
  counts_.assign(static_cast<std::size_t>(ranks), 0);
  MPI_Alltoall(none.data(), 1, MPI_INT, counts_.data(), 1, MPI_INT, partner_.inter());
  if (std::find(counts_.begin(), counts_.end(), kOutside) != counts_.end())
    throw RunError(
        "coupler: the solid sent an IB point outside the fluid's cells (the solid "
        "names it)");
  const std::vector<double> got = swap(partner_, {}, none, counts_, kPointValues);
  std::vector<RoutedPoint> points(got.size() / kPointValues);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double* v = &got[k * kPointValues];
    points[k] = {static_cast<long>(v[0]), {v[1], v[2], v[3]},
                 {v[4], v[5], v[6]},      v[7],
                 {v[8], v[9], v[10]},     v[11],
                 {v[12], v[13], v[14]}};
  }
  order_.resize(points.size());
  std::iota(order_.begin(), order_.end(), 0);
  std::sort(order_.begin(), order_.end(),
            [&](std::size_t a, std::size_t b) { return points[a].id < points[b].id; });
  std::vector<RoutedPoint> sorted(points.size());
  for (std::size_t k = 0; k < sorted.size(); ++k)
    sorted[k] = points[order_[k]];
  return sorted;
}

void PointRouter::send_forces(const std::vector<std::array<double, 3>>& forces) {
  UROSIM_CHECK(forces.size() == order_.size(), "coupler: ", forces.size(), " forces for ",
               order_.size(), " points received");
  // Back into the order the points came in: grouped by their solid rank.
  std::vector<double> send(forces.size() * 3);
  for (std::size_t k = 0; k < forces.size(); ++k)
    std::copy(forces[k].begin(), forces[k].end(), send.begin() + 3 * order_[k]);
  const std::vector<int> none(counts_.size(), 0);
  swap(partner_, send, counts_, none, 3);
}

std::vector<std::array<double, 3>> PointRouter::receive_forces() {
  const std::vector<int> none(counts_.size(), 0);
  const std::vector<double> got = swap(partner_, {}, none, counts_, 3);
  std::vector<std::array<double, 3>> forces(order_.size());
  for (std::size_t k = 0; k < order_.size(); ++k)
    forces[order_[k]] = {got[3 * k], got[3 * k + 1], got[3 * k + 2]};
  return forces;
}

}  // namespace urosim::coupler
