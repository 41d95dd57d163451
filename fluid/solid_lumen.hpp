#pragma once
/// The solid's lumen seen from the fluid of a coupled run (coupler/lumen_outline.hpp): where its
/// ends open on the fluid's faces, so `region: lumen` puts the PUJ and UVJ pressures on the
/// urine alone and the ambient pressure on the rest of those faces (ARCHITECTURE.md, protocol 4).
#include <Eigen/Dense>
#include <array>
#include <functional>
#include <vector>

#include "coupler/lumen_outline.hpp"
#include "fluid/lumen_geometry.hpp"

namespace urosim::fluid {

/// Inside ring `ring`'s polygon (its nodes in order around, a star-shaped section), for points
/// within `reach` (cm) of its plane (Newell's normal through the nodes' centroid): the opening
/// of the lumen's end on a face the ring lies on. A ring tilted against the face still tests
/// the face's points by their projection along the ring's normal.
std::function<bool(const std::array<double, 3>&)> lumen_opening(
    const coupler::LumenOutline& outline, int ring, double reach);

/// The solid's lumen as it moves, for the lumen diagnostics: between two rings the section is
/// the rings' polygons blended node by node, in the plane normal to the line through their
/// centroids, at the fraction along it where a point projects; the axial coordinate is the
/// solid's arc length blended the same way. A point belongs to the gap whose centroid segment
/// it projects onto (the nearest such, beyond the ends of the first and last gaps none).
class SolidLumen final : public LumenGeometry {
 public:
  explicit SolidLumen(const coupler::LumenOutline& outline);
  /// The node grid now (as LumenOutline::x). @throws RunError for one of another size.
  void update(const std::vector<double>& x);

  std::array<double, 2> range() const override { return {arc_.front(), arc_.back()}; }
  void centre_line(double h, double t, std::vector<std::array<double, 3>>& x,
                   std::vector<double>& axial) const override;
  std::optional<LumenPlace> place(const std::array<double, 3>& x, double t,
                                  double inset) const override;
  bool moves() const override { return true; }
  int along() const override { return -1; }

 private:
  struct Hit {
    int gap;
    double tau;    // the fraction from ring gap to gap + 1
    double inset;  // how far inside the section's polygon (cm; negative: outside)
  };
  std::optional<Hit> locate(const Eigen::Vector3d& x) const;

  int rings_ = 0, columns_ = 0;
  std::vector<double> arc_;
  std::vector<Eigen::Vector3d> x_;       // nodes (r, j) at r columns + j
  std::vector<Eigen::Vector3d> centre_;  // per ring
  std::vector<Eigen::AlignedBox3d> gap_box_;
};

}  // namespace urosim::fluid
