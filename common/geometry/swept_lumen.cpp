#include "common/geometry/swept_lumen.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/geometry/ib_points.hpp"
#include "common/geometry/wall_shapes.hpp"
#include "common/scene.hpp"

namespace urosim::geometry {
namespace {

using Vec3 = Eigen::Vector3d;

std::vector<double> rings_on(const Centerline& line, double element_size,
                             const std::array<double, 2>& seg) {
  UROSIM_CHECK(seg[0] >= 0 && seg[0] < seg[1] && seg[1] <= line.length() * (1 + 1e-9),
               line.source(), ": segment [", seg[0], ", ", seg[1],
               "] cm is not an interval of the line; accepted: 0 <= s0 < s1 <= ", line.length(),
               " cm");
  std::vector<double> s = SweptSurface::uniform_rings(seg[1] - seg[0], element_size);
  for (double& a : s)
    a = std::min(seg[0] + a, line.length());
  return s;
}

// Within d of an edge of the closed polygon.
bool near_polygon(const std::vector<Eigen::Vector2d>& v, const Eigen::Vector2d& p, double d) {
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    const Eigen::Vector2d e = v[i] - v[j];
    const double t = std::clamp((p - v[j]).dot(e) / e.squaredNorm(), 0.0, 1.0);
    if ((p - v[j] - t * e).squaredNorm() < d * d) return true;
  }
  return false;
}

}  // namespace

SweptLumen::SweptLumen(Centerline line, const CrossSection& section, double element_size,
                       int around, std::array<double, 2> segment,
                       const std::array<double, 3>& offset)
    : line_(std::move(line)),
      swept_(section, line_, rings_on(line_, element_size, segment), around),
      segment_{segment[0], std::min(segment[1], line_.length())},
      offset_(offset[0], offset[1], offset[2]),
      polygon_(swept_.section_points().inner) {
  for (const auto& p : polygon_)
    max_radius_ = std::max(max_radius_, p.norm());
  bounds_ = {{{1e300, 1e300, 1e300}, {-1e300, -1e300, -1e300}}};
  for (int k = 0; k + 1 < swept_.rings(); ++k) {
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (int r = k; r <= k + 1; ++r)
      for (int j = 0; j < swept_.points(); ++j) {
        const Vec3 x = swept_.inner(r, j) + offset_;
        lo = lo.cwiseMin(x);
        hi = hi.cwiseMax(x);
      }
    for (int d = 0; d < 3; ++d) {
      bounds_[0][d] = std::min(bounds_[0][d], lo[d]);
      bounds_[1][d] = std::max(bounds_[1][d], hi[d]);
    }
    gap_box_.push_back({lo - Vec3::Constant(max_radius_), hi + Vec3::Constant(max_radius_)});
  }
}

SweptLumen SweptLumen::from_scene(const Node& n, const std::filesystem::path& base_dir) {
  UROSIM_CHECK(n.has("centerline"), n.path_of("centerline"),
               ": required with shape: ureter; accepted: straight (with length: 6 cm, along +z) "
               "or a CSV file of x, y, z points in cm (from a scene in configs/: "
               "geometry/centerline_default.csv)");
  const std::string file = n.text("centerline");
  auto line = [&]() -> Centerline {
    if (file == "straight") {
      const double length = n.quantity("length", Dim::length);
      UROSIM_CHECK(length > 0, n.path_of("length"), ": ", length, " cm; accepted: > 0 cm");
      return Centerline::straight(length);
    }
    const std::filesystem::path p(file);
    try {
      return Centerline::read_csv(p.is_absolute() ? p : base_dir / p);
    } catch (const InputError& e) {
      throw InputError(cat(n.path_of("centerline"), ": ", e.what()));
    }
  }();
  const CrossSection section = n.has("cross_section")
                                   ? CrossSection::from_scene(n.child("cross_section"), base_dir)
                                   : CrossSection::star();
  const double element = n.quantity("element_size", Dim::length, 0.7);
  UROSIM_CHECK(element > 0, n.path_of("element_size"), ": ", element,
               " cm; accepted: > 0 cm (Table 4.1: 0.7 cm)");
  const long around = n.integer("around", 30);
  UROSIM_CHECK(around >= 3, n.path_of("around"), ": ", around,
               "; accepted: 3 or more points around each contour");
  std::array<double, 2> seg{0.0, line.length()};
  if (n.has("segment")) {
    const auto v = n.quantities("segment", Dim::length, 2);
    UROSIM_CHECK(v[0] >= 0 && v[0] < v[1] && v[1] <= line.length() * (1 + 1e-9),
                 n.path_of("segment"), ": [", v[0], ", ", v[1], "] cm is not an interval of ",
                 line.source(), "; accepted: [s0, s1] with 0 <= s0 < s1 <= ", line.length(), " cm");
    seg = {v[0], v[1]};
  }
  std::array<double, 3> offset{};
  if (n.has("offset")) {
    const auto v = n.quantities("offset", Dim::length, 3);
    offset = {v[0], v[1], v[2]};
  }
  try {
    return SweptLumen(std::move(line), section, element, static_cast<int>(around), seg, offset);
  } catch (const InputError& e) {
    throw InputError(cat(n.path(), ": ", e.what()));
  }
}

std::array<double, 3> SweptLumen::centre(double s) const {
  const Vec3 c = line_.position(s) + offset_;
  return {c[0], c[1], c[2]};
}

WallSurface SweptLumen::surface(double h) const {
  return surface(std::array<double, 3>{h, h, h});
}

WallSurface SweptLumen::surface(const std::array<double, 3>& cell) const {
  // Subdivided in index space (each coordinate over its cell size), at one cell: every
  // sub-triangle edge spans at most one cell along each axis, and on a grid three times longer
  // along the ureter than across (Table 4.2) the points along it are three times fewer.
  const double unit = *std::min_element(cell.begin(), cell.end());
  std::vector<double> nodes;
  nodes.reserve(3 * swept_.lumen_points().size());
  for (const Vec3& p : swept_.lumen_points())
    for (int d = 0; d < 3; ++d)
      nodes.push_back((p[d] + offset_[d]) * unit / cell[d]);
  const int m = swept_.points();
  IbOptions keep;
  keep.keep_triangles = true;
  WallSurface w{subdivide_quad_grid(nodes, swept_.rings(), m, unit, keep), {}};
  w.normal.resize(w.points.x.size());
  double total = 0;
  for (long p = 0; p < w.points.size(); ++p) {
    double* x = &w.points.x[3 * p];
    double* t = &w.points.triangles[9 * p];
    for (int d = 0; d < 3; ++d) {
      x[d] *= cell[d] / unit;
      for (int v = 0; v < 3; ++v)
        t[3 * v + d] *= cell[d] / unit;
    }
    const Vec3 a(t), b(t + 3), c(t + 6);
    w.points.area[p] = 0.5 * (b - a).cross(c - a).norm();
    total += w.points.area[p];
    // The quad's normal from its diagonals, turned away from the line: the lumen is
    // star-shaped about it (the ray samplings require it), so outward is the side off-axis.
    const int r = w.points.parent[p] / m, j = w.points.parent[p] % m;
    const Vec3 n = (swept_.inner(r + 1, j + 1) - swept_.inner(r, j))
                       .cross(swept_.inner(r, j + 1) - swept_.inner(r + 1, j))
                       .normalized();
    const Vec3 centre = 0.5 * (swept_.frame(r).position + swept_.frame(r + 1).position) + offset_;
    const double sign = n.dot(Vec3(x) - centre) >= 0 ? 1.0 : -1.0;
    for (int d = 0; d < 3; ++d)
      w.normal[3 * p + d] = sign * n[d];
  }
  w.points.stats.total_area = total;
  w.points.triangles.clear();
  w.points.triangles.shrink_to_fit();
  return w;
}

bool SweptLumen::contains(const std::array<double, 3>& x, double grow) const {
  return arc_length_of(x, grow).has_value();
}

std::optional<double> SweptLumen::arc_length_of(const std::array<double, 3>& xa,
                                                double grow) const {
  const Vec3 x(xa[0], xa[1], xa[2]);
  // A shrunk lumen (grow < 0) is searched as the whole one: its gaps' boxes meet at the rings.
  const double reach = std::max(grow, 0.0);
  double best = (max_radius_ + reach) * (max_radius_ + reach), s_best = -1;
  for (std::size_t k = 0; k < gap_box_.size(); ++k) {
    if ((x.array() < gap_box_[k][0].array() - reach).any() ||
        (x.array() > gap_box_[k][1].array() + reach).any())
      continue;
    // The nearest point of the gap's stretch of line: Gauss-Newton on |x - c(s)|^2 from its
    // middle (the bend's radius is far above the distance, so it converges in a few steps).
    const double a = swept_.arc_length(static_cast<int>(k)),
                 b = swept_.arc_length(static_cast<int>(k) + 1);
    double s = 0.5 * (a + b);
    for (int it = 0; it < 8; ++it) {
      const double ds = (x - offset_ - line_.position(s)).dot(line_.tangent(s));
      s = std::clamp(s + ds, a, b);
      if (std::abs(ds) < 1e-12 * (b - a)) break;
    }
    const double d2 = (x - offset_ - line_.position(s)).squaredNorm();
    if (d2 <= best) {
      best = d2;
      s_best = s;
    }
  }
  if (s_best < 0) return std::nullopt;
  const Frame f = line_.frame(s_best);
  const Vec3 r = x - offset_ - f.position;
  // Beyond an end of the segment (the nearest point is the end, the offset along the line):
  // outside; on the end's plane itself (a box face where the lumen opens): inside.
  const double along = r.dot(f.tangent), slack = 1e-9 * (segment_[1] - segment_[0]);
  if (std::abs(along) > slack && (s_best <= segment_[0] + slack || s_best >= segment_[1] - slack))
    return std::nullopt;
  const Eigen::Vector2d uv(r.dot(f.u), r.dot(f.v));
  const bool inside = inside_polygon(polygon_, uv);
  if (!inside && !(grow > 0 && near_polygon(polygon_, uv, grow))) return std::nullopt;
  if (grow < 0 && (!inside || near_polygon(polygon_, uv, -grow))) return std::nullopt;
  return s_best;
}

}  // namespace urosim::geometry
