#include "fluid/solid_lumen.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <vector>

namespace urosim::fluid {

std::function<bool(const std::array<double, 3>&)> lumen_opening(
    const coupler::LumenOutline& outline, int ring, double reach) {
  const int m = outline.columns;
  std::vector<Eigen::Vector3d> x(m);
  Eigen::Vector3d c = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
  for (int j = 0; j < m; ++j) {
    const auto p = outline.node(ring, j);
    x[j] = {p[0], p[1], p[2]};
    c += x[j] / m;
  }
  for (int j = 0; j < m; ++j)  // Newell: the polygon's area vector
    n += x[j].cross(x[(j + 1) % m]);
  n.normalize();
  const Eigen::Vector3d e1 = ((x[0] - c) - (x[0] - c).dot(n) * n).normalized();
  const Eigen::Vector3d e2 = n.cross(e1);
  std::vector<Eigen::Vector2d> polygon(m);
  for (int j = 0; j < m; ++j)
    polygon[j] = {(x[j] - c).dot(e1), (x[j] - c).dot(e2)};
  return [=](const std::array<double, 3>& at) {
    const Eigen::Vector3d d = Eigen::Vector3d(at[0], at[1], at[2]) - c;
    if (std::abs(d.dot(n)) > reach) return false;
    const Eigen::Vector2d q(d.dot(e1), d.dot(e2));
    bool inside = false;  // crossings of a ray along +e1
    for (int j = 0, k = m - 1; j < m; k = j++) {
      const Eigen::Vector2d &a = polygon[j], &b = polygon[k];
      if ((a.y() > q.y()) != (b.y() > q.y()) &&
          q.x() < a.x() + (q.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
        inside = !inside;
    }
    return inside;
  };
}

}  // namespace urosim::fluid
