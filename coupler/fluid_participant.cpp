#include "coupler/fluid_participant.hpp"

#include <limits>

#include "common/error.hpp"

namespace urosim::coupler {

LumenOutline FluidParticipant::connect(const WallRequest& request) {
  send_request(partner_, request);
  LumenOutline outline = receive_outline(partner_);
  lumen_each_window_ = request.lumen_each_window;
  if (lumen_each_window_)
    next_ = {outline.x, std::vector<double>(outline.contractions.size(),
                                            std::numeric_limits<double>::quiet_NaN())};
  stepped_ = next_;
  return outline;
}

void FluidParticipant::initialize(const Ownership& ownership) {
  send_ownership(partner_, ownership);
}

WindowAction FluidParticipant::receive(std::vector<RoutedPoint>& points) {
  int word = 0;
  MPI_Bcast(&word, 1, MPI_INT, 0, partner_.inter());
  UROSIM_CHECK(word >= 1 && word <= 3, "coupler: the solid sent ", word,
               " where a window's word (1 step, 2 repeat, 3 finish) was due");
  const auto action = static_cast<WindowAction>(word);
  // The step just taken had the lumen that came with its points; kFinish brings none.
  stepped_ = next_;
  if (action != WindowAction::kFinish) {
    points = router_.receive_points();
    if (lumen_each_window_) next_ = receive_lumen_state(partner_);
  }
  return action;
}

void FluidParticipant::send_forces(const std::vector<std::array<double, 3>>& on_wall,
                                   const std::array<double, 3>& spread,
                                   const std::vector<std::array<double, 3>>* raw) {
  double total[3] = {-spread[0], -spread[1], -spread[2]};  // on the wall
  MPI_Bcast(total, 3, MPI_DOUBLE, partner_.broadcast_root(), partner_.inter());
  router_.send_forces(on_wall);
  if (raw) router_.send_forces(*raw);
}

}  // namespace urosim::coupler
