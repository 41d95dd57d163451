#pragma once
/// The solid's IB points to the fluid rank that owns each one, and each point's force back
/// (ARCHITECTURE.md, protocol 3): M x N over the inter-communicator, one all-to-all each way,
/// routed afresh at every exchange, so a point that moved across sub-domains goes to its new
/// owner. The fluid sends its ownership (common/ownership.hpp) once; both sides then place a
/// point on a sub-domain's edge alike. urosim's solid runs on one rank; any number works.
#include <array>
#include <vector>

#include "common/ownership.hpp"
#include "coupler/partner.hpp"

namespace urosim::coupler {

struct RoutedPoint {
  long id = 0;
  std::array<double, 3> x{}, v{};  ///< cm, cm/s
  double area = 0;                 ///< cm2
  /// The force the fluid put on the wall at this point in the last window (dyn): the forcing
  /// loop's start, carried by the solid so it follows the point across fluid ranks and back to
  /// a window's start when the implicit scheme repeats it.
  std::array<double, 3> f{};
  /// The Robin coupling (coupling.robin): the wall's mass at this point (g; 0: the plain
  /// condition) and the force on the wall its velocity v was computed under at t_n+1 (dyn).
  double mass = 0;
  std::array<double, 3> f_ref{};
};

/// Fluid side, collective over both programs: the fluid's leader sends `ownership`.
void send_ownership(const Partner& partner, const Ownership& ownership);
/// Solid side, collective: the fluid's ownership, on every solid rank.
Ownership receive_ownership(const Partner& partner);

class PointRouter {
 public:
  explicit PointRouter(const Partner& partner) : partner_(partner) {}

  /// Solid side, collective over both programs: each point to the fluid rank that owns x.
  /// @throws RunError, on both programs alike, when a point lies outside the fluid's cells
  /// (this side names the point).
  void send_points(const Ownership& fluid, const std::vector<RoutedPoint>& points);
  /// Fluid side, collective: this rank's points, ascending by id (any solid decomposition gives
  /// the same list).
  std::vector<RoutedPoint> receive_points();
  /// Fluid side, collective: the force of each point received, in receive_points()' order.
  void send_forces(const std::vector<std::array<double, 3>>& forces);
  /// Solid side, collective: the forces, in send_points()' order (dyn).
  std::vector<std::array<double, 3>> receive_forces();

 private:
  const Partner& partner_;
  // Per remote rank, how many points went (solid) or came (fluid); and where each sent or
  // received point sits in the caller's order.
  std::vector<int> counts_;
  std::vector<std::size_t> order_;
};

}  // namespace urosim::coupler
