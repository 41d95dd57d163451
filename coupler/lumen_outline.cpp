#include "coupler/lumen_outline.hpp"

#include "common/error.hpp"

namespace urosim::coupler {

void send_request(const Partner& partner, const WallRequest& r) {
  double v[5] = {r.spacing[0], r.spacing[1], r.spacing[2], r.wall_offset,
                 r.lumen_each_window ? 1.0 : 0.0};
  MPI_Bcast(v, 5, MPI_DOUBLE, partner.broadcast_root(), partner.inter());
}

WallRequest receive_request(const Partner& partner) {
  double v[5] = {};
  MPI_Bcast(v, 5, MPI_DOUBLE, 0, partner.inter());
  return {{v[0], v[1], v[2]}, v[3], v[4] != 0};
}

void send_outline(const Partner& partner, const LumenOutline& o) {
  UROSIM_CHECK(o.rings >= 2 && o.columns >= 3 &&
                   o.x.size() == 3 * static_cast<std::size_t>(o.rings) * o.columns &&
                   o.points.size() % 3 == 0 && o.arc.size() == static_cast<std::size_t>(o.rings),
               "coupler: a lumen outline of ", o.rings, " rings x ", o.columns, " columns with ",
               o.x.size(), " coordinates, ", o.arc.size(), " arc lengths and ", o.points.size(),
               " point coordinates");
  const int root = partner.broadcast_root();
  // The contractions' names, each ended by a newline.
  std::string names;
  for (const auto& c : o.contractions)
    names += c + "\n";
  long sizes[4] = {o.rings, o.columns, static_cast<long>(o.points.size()),
                   static_cast<long>(names.size())};
  MPI_Bcast(sizes, 4, MPI_LONG, root, partner.inter());
  MPI_Bcast(const_cast<double*>(o.x.data()), static_cast<int>(o.x.size()), MPI_DOUBLE, root,
            partner.inter());
  MPI_Bcast(const_cast<double*>(o.points.data()), static_cast<int>(o.points.size()), MPI_DOUBLE,
            root, partner.inter());
  MPI_Bcast(const_cast<double*>(o.arc.data()), o.rings, MPI_DOUBLE, root, partner.inter());
  MPI_Bcast(names.data(), static_cast<int>(names.size()), MPI_CHAR, root, partner.inter());
}

LumenOutline receive_outline(const Partner& partner) {
  long sizes[4] = {};
  MPI_Bcast(sizes, 4, MPI_LONG, 0, partner.inter());
  LumenOutline o;
  o.rings = static_cast<int>(sizes[0]);
  o.columns = static_cast<int>(sizes[1]);
  o.x.resize(3 * static_cast<std::size_t>(o.rings) * o.columns);
  o.points.resize(static_cast<std::size_t>(sizes[2]));
  MPI_Bcast(o.x.data(), static_cast<int>(o.x.size()), MPI_DOUBLE, 0, partner.inter());
  MPI_Bcast(o.points.data(), static_cast<int>(o.points.size()), MPI_DOUBLE, 0, partner.inter());
  o.arc.resize(static_cast<std::size_t>(o.rings));
  MPI_Bcast(o.arc.data(), o.rings, MPI_DOUBLE, 0, partner.inter());
  std::string names(static_cast<std::size_t>(sizes[3]), '\0');
  MPI_Bcast(names.data(), static_cast<int>(names.size()), MPI_CHAR, 0, partner.inter());
  for (std::size_t a = 0, b; (b = names.find('\n', a)) != std::string::npos; a = b + 1)
    o.contractions.push_back(names.substr(a, b - a));
  return o;
}

void send_lumen_state(const Partner& partner, const LumenState& state) {
  const int root = partner.broadcast_root();
  long sizes[2] = {static_cast<long>(state.x.size()), static_cast<long>(state.fronts.size())};
  MPI_Bcast(sizes, 2, MPI_LONG, root, partner.inter());
  MPI_Bcast(const_cast<double*>(state.x.data()), static_cast<int>(sizes[0]), MPI_DOUBLE, root,
            partner.inter());
  MPI_Bcast(const_cast<double*>(state.fronts.data()), static_cast<int>(sizes[1]), MPI_DOUBLE, root,
            partner.inter());
}

LumenState receive_lumen_state(const Partner& partner) {
  long sizes[2] = {};
  MPI_Bcast(sizes, 2, MPI_LONG, 0, partner.inter());
  LumenState state;
  state.x.resize(static_cast<std::size_t>(sizes[0]));
  state.fronts.resize(static_cast<std::size_t>(sizes[1]));
  MPI_Bcast(state.x.data(), static_cast<int>(sizes[0]), MPI_DOUBLE, 0, partner.inter());
  MPI_Bcast(state.fronts.data(), static_cast<int>(sizes[1]), MPI_DOUBLE, 0, partner.inter());
  return state;
}

}  // namespace urosim::coupler
