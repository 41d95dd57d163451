#include "fluid/solid_lumen.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "common/error.hpp"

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

SolidLumen::SolidLumen(const coupler::LumenOutline& outline)
    : rings_(outline.rings), columns_(outline.columns), arc_(outline.arc) {
  UROSIM_CHECK(rings_ >= 2 && arc_.size() == static_cast<std::size_t>(rings_),
               "coupler: the solid's lumen has ", rings_, " rings and ", arc_.size(),
               " arc lengths; the lumen diagnostics need at least 2 rings, one arc length each");
  update(outline.x);
}

void SolidLumen::update(const std::vector<double>& x) {
  const std::size_t n = static_cast<std::size_t>(rings_) * columns_;
  if (x.size() != 3 * n)
    throw RunError(cat("coupler: the solid's lumen state has ", x.size(), " coordinates for ",
                       rings_, " rings x ", columns_, " columns"));
  x_.resize(n);
  centre_.assign(rings_, Eigen::Vector3d::Zero());
  for (int r = 0; r < rings_; ++r)
    for (int j = 0; j < columns_; ++j) {
      const std::size_t k = static_cast<std::size_t>(r) * columns_ + j;
      x_[k] = {x[3 * k], x[3 * k + 1], x[3 * k + 2]};
      centre_[r] += x_[k] / columns_;
    }
  gap_box_.assign(rings_ - 1, Eigen::AlignedBox3d());
  for (int r = 0; r + 1 < rings_; ++r)
    for (int j = 0; j < columns_; ++j) {
      gap_box_[r].extend(x_[static_cast<std::size_t>(r) * columns_ + j]);
      gap_box_[r].extend(x_[static_cast<std::size_t>(r + 1) * columns_ + j]);
    }
}

std::optional<SolidLumen::Hit> SolidLumen::locate(const Eigen::Vector3d& x) const {
  // The gap whose centroid segment x projects onto (past its ends by the least, between gaps
  // on a bend's outside), the first and last gaps not beyond the lumen's ends.
  int gap = -1;
  double tau = 0, off = std::numeric_limits<double>::infinity();
  for (int r = 0; r + 1 < rings_; ++r) {
    if (!gap_box_[r].contains(x)) continue;
    const Eigen::Vector3d e = centre_[r + 1] - centre_[r];
    const double t = (x - centre_[r]).dot(e) / e.squaredNorm();
    if ((r == 0 && t < 0) || (r + 2 == rings_ && t > 1)) continue;
    const double beyond = std::max({0.0, -t, t - 1});
    if (beyond < off) {
      off = beyond;
      gap = r;
      tau = std::clamp(t, 0.0, 1.0);
    }
  }
  if (gap < 0) return std::nullopt;
  const Eigen::Vector3d n = (centre_[gap + 1] - centre_[gap]).normalized();
  const Eigen::Vector3d c = (1 - tau) * centre_[gap] + tau * centre_[gap + 1];
  const auto node = [&](int j) {
    const std::size_t k = static_cast<std::size_t>(gap) * columns_ + j;
    return Eigen::Vector3d((1 - tau) * x_[k] + tau * x_[k + columns_]);
  };
  const Eigen::Vector3d p0 = node(0) - c;
  const Eigen::Vector3d e1 = (p0 - p0.dot(n) * n).normalized(), e2 = n.cross(e1);
  const auto in_plane = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector2d((p - c).dot(e1), (p - c).dot(e2));
  };
  const Eigen::Vector2d q = in_plane(x);
  bool inside = false;  // crossings of a ray along +e1
  double edge = std::numeric_limits<double>::infinity();
  // The blended polygon's edges (node j, the one before it), each node projected once.
  Eigen::Vector2d b = in_plane(node(columns_ - 1));
  for (int j = 0; j < columns_; ++j) {
    const Eigen::Vector2d a = in_plane(node(j));
    if ((a.y() > q.y()) != (b.y() > q.y()) &&
        q.x() < a.x() + (q.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      inside = !inside;
    const Eigen::Vector2d ab = b - a;
    const double s = std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    edge = std::min(edge, (q - a - s * ab).norm());
    b = a;
  }
  return Hit{gap, tau, inside ? edge : -edge};
}

void SolidLumen::centre_line(double h, double, std::vector<std::array<double, 3>>& x,
                             std::vector<double>& axial) const {
  x.clear();
  axial.clear();
  for (int r = 0; r + 1 < rings_; ++r) {
    const Eigen::Vector3d e = centre_[r + 1] - centre_[r];
    const int n = std::max(1, static_cast<int>(std::ceil(e.norm() / h)));
    for (int k = 0; k < n + (r + 2 == rings_ ? 1 : 0); ++k) {
      const double t = static_cast<double>(k) / n;
      const Eigen::Vector3d p = centre_[r] + t * e;
      x.push_back({p[0], p[1], p[2]});
      axial.push_back((1 - t) * arc_[r] + t * arc_[r + 1]);
    }
  }
}

std::optional<LumenPlace> SolidLumen::place(const std::array<double, 3>& x, double,
                                            double inset) const {
  const auto hit = locate({x[0], x[1], x[2]});
  if (!hit || hit->inset <= 0) return std::nullopt;
  const Eigen::Vector3d n = (centre_[hit->gap + 1] - centre_[hit->gap]).normalized();
  return LumenPlace{(1 - hit->tau) * arc_[hit->gap] + hit->tau * arc_[hit->gap + 1],
                    {n[0], n[1], n[2]},
                    hit->inset > inset};
}

}  // namespace urosim::fluid
