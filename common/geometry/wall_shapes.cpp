#include "common/geometry/wall_shapes.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace urosim::geometry {
namespace {

using Vec3 = Eigen::Vector3d;

const std::vector<std::string> kNames{"tube", "duct", "channel", "cylinder", "sphere", "ureter"};

// The two directions across `axis`, in cyclic order (so that e_a x e_b = e_axis).
std::array<int, 2> across(int axis) {
  return {(axis + 1) % 3, (axis + 2) % 3};
}

Vec3 vec(const std::array<double, 3>& a) {
  return {a[0], a[1], a[2]};
}

// A ring grid around the axis: `rings` at the span's ends, the cross-section's nodes given in
// (a, b) coordinates about the axis.
std::vector<double> ring_nodes(const WallShape& s, const std::vector<std::array<double, 2>>& ring) {
  const auto [a, b] = across(s.axis);
  std::vector<double> nodes;
  for (const double z : s.box[s.axis])
    for (const auto& q : ring) {
      std::array<double, 3> x{};
      x[s.axis] = z;
      x[a] = s.centre[a] + q[0];
      x[b] = s.centre[b] + q[1];
      nodes.insert(nodes.end(), x.begin(), x.end());
    }
  return nodes;
}

// Moves point p onto the cylinder of radius R about the axis (or the sphere about the centre)
// and sets its normal; sign +1 points the normal away from the axis.
void onto_round(WallSurface& w, long p, const WallShape& s, bool sphere, double sign) {
  Vec3 x(&w.points.x[3 * p]);
  Vec3 r = x - vec(s.centre);
  if (!sphere) r[s.axis] = 0;
  const double rho = r.norm();
  const Vec3 n = r / rho;
  x += (s.radius - rho) * n;
  w.points.area[p] *= sphere ? (s.radius / rho) * (s.radius / rho) : s.radius / rho;
  for (int d = 0; d < 3; ++d) {
    w.points.x[3 * p + d] = x[d];
    w.normal[3 * p + d] = sign * n[d];
  }
}

WallSurface round_tube(const WallShape& s, double h, double sign) {
  // Chords of an n-gon; the move onto the circle stretches them by at most 1 / cos(pi / n):
  // subdivide at h cos(pi / n).
  const int n = std::max(8, static_cast<int>(std::ceil(2 * M_PI * s.radius / h)));
  std::vector<std::array<double, 2>> ring;
  for (int j = 0; j < n; ++j)
    ring.push_back({s.radius * std::cos(2 * M_PI * j / n), s.radius * std::sin(2 * M_PI * j / n)});
  const std::vector<double> nodes = ring_nodes(s, ring);
  WallSurface w{subdivide_quad_grid(nodes, 2, n, h * std::cos(M_PI / n)), {}};
  w.normal.resize(w.points.x.size());
  for (long p = 0; p < w.points.size(); ++p)
    onto_round(w, p, s, false, sign);
  return w;
}

WallSurface square_duct(const WallShape& s, double h) {
  const double r = s.radius;
  const std::vector<std::array<double, 2>> ring{{-r, -r}, {r, -r}, {r, r}, {-r, r}};
  const std::vector<double> nodes = ring_nodes(s, ring);
  WallSurface w{subdivide_quad_grid(nodes, 2, 4, h), {}};
  const auto [a, b] = across(s.axis);
  w.normal.resize(w.points.x.size());
  // Flat sides: each point's normal is its side's (the column j of its parent quad).
  for (long p = 0; p < w.points.size(); ++p) {
    const int j = w.points.parent[p] % 4;
    const std::array<std::array<double, 2>, 4> side{{{0, -1}, {1, 0}, {0, 1}, {-1, 0}}};
    w.normal[3 * p + a] = side[j][0];
    w.normal[3 * p + b] = side[j][1];
  }
  return w;
}

WallSurface plane_pair(const WallShape& s, double h) {
  // A grid of quads no wider than h / sqrt 2 each way, each cut into two triangles: every edge,
  // diagonals included, is at most h.
  const auto [a, b] = across(s.axis);
  const double la = s.box[a][1] - s.box[a][0], lb = s.box[b][1] - s.box[b][0];
  const int na = std::max(1, static_cast<int>(std::ceil(la * M_SQRT2 / h)));
  const int nb = std::max(1, static_cast<int>(std::ceil(lb * M_SQRT2 / h)));
  WallSurface w;
  for (const double side : {-1.0, 1.0}) {
    std::vector<double> nodes;
    for (int j = 0; j <= nb; ++j)
      for (int i = 0; i <= na; ++i) {
        std::array<double, 3> x{};
        x[s.axis] = s.centre[s.axis] + side * s.radius;
        x[a] = s.box[a][0] + la * i / na;
        x[b] = s.box[b][0] + lb * j / nb;
        nodes.insert(nodes.end(), x.begin(), x.end());
      }
    std::vector<std::array<int, 3>> tris;
    for (int j = 0; j < nb; ++j)
      for (int i = 0; i < na; ++i) {
        const int n0 = j * (na + 1) + i, n1 = n0 + 1, n2 = n0 + na + 1, n3 = n2 + 1;
        tris.push_back({n0, n1, n3});
        tris.push_back({n0, n3, n2});
      }
    IbPointSet half = subdivide_triangles(nodes, tris, h);
    const long offset = w.points.size();
    for (long p = 0; p < half.size(); ++p) {
      w.points.x.insert(w.points.x.end(), &half.x[3 * p], &half.x[3 * p] + 3);
      w.points.area.push_back(half.area[p]);
      w.points.id.push_back(offset + p);
      w.points.parent.push_back(half.parent[p]);
      std::array<double, 3> n{};
      n[s.axis] = side;
      w.normal.insert(w.normal.end(), n.begin(), n.end());
    }
    IbPointStats& t = w.points.stats;
    t.h = h;
    t.points += half.stats.points;
    t.total_area += half.stats.total_area;
    t.min_edge = offset == 0 ? half.stats.min_edge : std::min(t.min_edge, half.stats.min_edge);
    t.max_edge = std::max(t.max_edge, half.stats.max_edge);
    t.below_half_h += half.stats.below_half_h;
  }
  return w;
}

WallSurface sphere(const WallShape& s, double h) {
  // An icosahedron's faces, subdivided; its face centres lie at 0.795 R, so the move onto the
  // sphere stretches an edge by at most 1 / 0.795: subdivide at 0.79 h.
  const double t = (1 + std::sqrt(5.0)) / 2;
  const std::vector<Vec3> v0{{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                             {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                             {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  const std::vector<std::array<int, 3>> faces{
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  std::vector<double> nodes;
  for (const Vec3& p : v0) {
    const Vec3 x = vec(s.centre) + s.radius * p.normalized();
    nodes.insert(nodes.end(), {x[0], x[1], x[2]});
  }
  IbOptions o;
  o.uniform_triangle_count = true;
  WallSurface w{subdivide_triangles(nodes, faces, 0.79 * h, o), {}};
  w.normal.resize(w.points.x.size());
  for (long p = 0; p < w.points.size(); ++p)
    onto_round(w, p, s, true, -1.0);
  return w;
}

}  // namespace

std::vector<std::string> wall_shape_names() {
  return kNames;
}

WallShape::Kind wall_shape_kind(const std::string& name) {
  for (std::size_t k = 0; k < kNames.size(); ++k)
    if (kNames[k] == name) return static_cast<WallShape::Kind>(k);
  throw InputError(
      cat("wall shape '", name, "': accepted: tube, duct, channel, cylinder, sphere, ureter"));
}

WallSurface make_wall(const WallShape& s, double h) {
  UROSIM_CHECK(std::isfinite(h) && h > 0, "wall: the point spacing ", h, " cm must be > 0");
  UROSIM_CHECK(s.radius > 0, "wall: the radius (half side, half gap) ", s.radius,
               " cm must be > 0");
  using K = WallShape::Kind;
  if (s.kind == K::kUreter) {
    UROSIM_CHECK(s.lumen, "wall: a ureter shape without its lumen");
    if (s.cell[0] > 0) {
      // A finer spacing than the cells (h below the smallest) scales every axis alike.
      const double smallest = std::min({s.cell[0], s.cell[1], s.cell[2]});
      return s.lumen->surface(std::array<double, 3>{
          s.cell[0] * h / smallest, s.cell[1] * h / smallest, s.cell[2] * h / smallest});
    }
    return s.lumen->surface(h);
  }
  if (s.kind != K::kSphere && s.kind != K::kChannel)
    UROSIM_CHECK(s.box[s.axis][1] > s.box[s.axis][0], "wall: the span along the axis, ",
                 s.box[s.axis][0], " to ", s.box[s.axis][1], " cm, is empty");
  WallSurface w;
  switch (s.kind) {
    case K::kTube:
      w = round_tube(s, h, 1.0);
      break;
    case K::kCylinder:
      w = round_tube(s, h, -1.0);
      break;
    case K::kDuct:
      w = square_duct(s, h);
      break;
    case K::kChannel:
      w = plane_pair(s, h);
      break;
    case K::kSphere:
      w = sphere(s, h);
      break;
    case K::kUreter:
      break;
  }
  // The moves onto the surface changed the areas: their sum again.
  double total = 0;
  for (const double a : w.points.area)
    total += a;
  w.points.stats.total_area = total;
  return w;
}

bool in_lumen(const WallShape& s, const std::array<double, 3>& x, double grow) {
  const auto [a, b] = across(s.axis);
  const double da = x[a] - s.centre[a], db = x[b] - s.centre[b];
  const bool within =
      x[s.axis] >= s.box[s.axis][0] && x[s.axis] <= s.box[s.axis][1] && s.radius + grow > 0;
  switch (s.kind) {
    case WallShape::Kind::kTube:
      return within && da * da + db * db < (s.radius + grow) * (s.radius + grow);
    case WallShape::Kind::kDuct:
      return within && std::abs(da) < s.radius + grow && std::abs(db) < s.radius + grow;
    case WallShape::Kind::kChannel:
      return s.radius + grow > 0 && std::abs(x[s.axis] - s.centre[s.axis]) < s.radius + grow;
    case WallShape::Kind::kUreter:
      return s.lumen->contains(x, grow);
    default:
      return false;
  }
}

}  // namespace urosim::geometry
