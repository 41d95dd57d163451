// Sweeping a cross-section along a centre line: rings placed in rotation-minimising frames.
#include "common/geometry/swept_surface.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace urosim::geometry {

SweptSurface::SweptSurface(const CrossSection& section, const Centerline& line,
                           std::vector<double> ring_arc_lengths, int points)
    : SweptSurface(section, line, std::move(ring_arc_lengths), points, section.sampling()) {}

SweptSurface::SweptSurface(const CrossSection& section, const Centerline& line,
                           std::vector<double> ring_arc_lengths, int points, Sampling sampling)
    : arc_(std::move(ring_arc_lengths)) {
  // A ring plane cuts its neighbours wherever the wall reaches past the centre of curvature.
  line.check_bends(section.outer_extent());
  const double length = line.length(), slack = 1e-9 * length;
  UROSIM_CHECK(arc_.size() >= 2, line.source(), ": a swept surface needs at least 2 rings (got ",
               arc_.size(), ")");
  for (std::size_t k = 0; k < arc_.size(); ++k) {
    UROSIM_CHECK(arc_[k] >= -slack && arc_[k] <= length + slack, line.source(), ": ring ", k,
                 " at arc length ", arc_[k], " cm is off the line; accepted: 0 to ", length, " cm");
    UROSIM_CHECK(k == 0 || arc_[k] > arc_[k - 1], line.source(), ": ring ", k, " at arc length ",
                 arc_[k], " cm does not follow ring ", k - 1, " at ", arc_[k - 1],
                 " cm; accepted: strictly increasing arc lengths");
  }
  section_ = section.points(points, sampling);
  const int n = static_cast<int>(section_.inner.size());
  frames_.reserve(arc_.size());
  inner_.reserve(arc_.size() * n);
  outer_.reserve(arc_.size() * n);
  for (const double s : arc_) {
    frames_.push_back(line.frame(s));
    for (int j = 0; j < n; ++j) {
      inner_.push_back(frames_.back().place(section_.inner[j]));
      outer_.push_back(frames_.back().place(section_.outer[j]));
    }
  }
}

std::vector<double> SweptSurface::uniform_rings(double length, double element_size) {
  UROSIM_CHECK(length > 0, "swept surface: the centre line's length must be > 0 (got ", length,
               " cm)");
  UROSIM_CHECK(element_size > 0 && std::isfinite(element_size),
               "swept surface: the longitudinal element size must be > 0 (got ", element_size,
               " cm)");
  // The slack keeps an exact multiple (21 cm at 0.7 cm) at its 30 intervals despite round-off.
  const int m = std::max(1, static_cast<int>(std::ceil(length / element_size - 1e-9)));
  std::vector<double> s(m + 1);
  for (int k = 0; k <= m; ++k)
    s[k] = length * k / m;
  s[m] = length;
  return s;
}

std::vector<std::array<int, 4>> SweptSurface::lumen_quads() const {
  std::vector<std::array<int, 4>> q;
  q.reserve((rings() - 1) * points());
  for (int k = 0; k + 1 < rings(); ++k)
    for (int j = 0; j < points(); ++j)
      q.push_back({index(k, j), index(k, j + 1), index(k + 1, j + 1), index(k + 1, j)});
  return q;
}

}  // namespace urosim::geometry
