#include "coupler/lumen_outline.hpp"

#include "common/error.hpp"

namespace urosim::coupler {

void send_request(const Partner& partner, const WallRequest& r) {
  double v[4] = {r.spacing[0], r.spacing[1], r.spacing[2], r.wall_offset};
  MPI_Bcast(v, 4, MPI_DOUBLE, partner.broadcast_root(), partner.inter());
}

WallRequest receive_request(const Partner& partner) {
  double v[4] = {};
  MPI_Bcast(v, 4, MPI_DOUBLE, 0, partner.inter());
  return {{v[0], v[1], v[2]}, v[3]};
}

void send_outline(const Partner& partner, const LumenOutline& o) {
  UROSIM_CHECK(o.rings >= 2 && o.columns >= 3 &&
                   o.x.size() == 3 * static_cast<std::size_t>(o.rings) * o.columns &&
                   o.points.size() % 3 == 0,
               "coupler: a lumen outline of ", o.rings, " rings x ", o.columns, " columns with ",
               o.x.size(), " coordinates and ", o.points.size(), " point coordinates");
  const int root = partner.broadcast_root();
  long sizes[3] = {o.rings, o.columns, static_cast<long>(o.points.size())};
  MPI_Bcast(sizes, 3, MPI_LONG, root, partner.inter());
  MPI_Bcast(const_cast<double*>(o.x.data()), static_cast<int>(o.x.size()), MPI_DOUBLE, root,
            partner.inter());
  MPI_Bcast(const_cast<double*>(o.points.data()), static_cast<int>(o.points.size()), MPI_DOUBLE,
            root, partner.inter());
}

LumenOutline receive_outline(const Partner& partner) {
  long sizes[3] = {};
  MPI_Bcast(sizes, 3, MPI_LONG, 0, partner.inter());
  LumenOutline o;
  o.rings = static_cast<int>(sizes[0]);
  o.columns = static_cast<int>(sizes[1]);
  o.x.resize(3 * static_cast<std::size_t>(o.rings) * o.columns);
  o.points.resize(static_cast<std::size_t>(sizes[2]));
  MPI_Bcast(o.x.data(), static_cast<int>(o.x.size()), MPI_DOUBLE, 0, partner.inter());
  MPI_Bcast(o.points.data(), static_cast<int>(o.points.size()), MPI_DOUBLE, 0, partner.inter());
  return o;
}

}  // namespace urosim::coupler
