#include "common/geometry/ib_points.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_set>

#include "common/error.hpp"

namespace urosim::geometry {
namespace {

using Vec3 = Eigen::Vector3d;
using Weights = std::array<double, 4>;

// The bounds are checked with this relative slack: L / ceil(L / h) <= h holds exactly, but the
// sub-triangle's edge is recomputed from interpolated vertices and may exceed h by an ulp or two.
constexpr double kSlack = 1e-12;

Vec3 at(std::span<const double> x, int node) {
  return {x[3 * node], x[3 * node + 1], x[3 * node + 2]};
}

int count_for(double length, double h) {
  return std::max(1, static_cast<int>(std::ceil(length / h)));
}

// Neumaier's compensated sum: a million areas summed naively lose up to 1e-10 relative.
class Sum {
 public:
  void add(double v) {
    const double t = s_ + v;
    c_ += std::abs(s_) >= std::abs(v) ? (s_ - t) + v : (v - t) + s_;
    s_ = t;
  }
  double value() const { return s_ + c_; }

 private:
  double s_ = 0, c_ = 0;
};

// A vertex of a sub-triangle: its position and its weights on the parent's (up to 4) nodes.
struct Vertex {
  Vec3 p;
  Weights w;
};

// Appends sub-triangles as points and keeps the edge statistics.
class PointWriter {
 public:
  PointWriter(IbPointSet& out, std::span<const double> nodes, double h, bool keep, long expected)
      : out_(out), nodes_(nodes), h_(h), keep_(keep) {
    out_.x.reserve(3 * expected);
    out_.area.reserve(expected);
    out_.id.reserve(expected);
    out_.parent.reserve(expected);
    out_.node.reserve(4 * expected);
    out_.weight.reserve(4 * expected);
    if (keep_) out_.triangles.reserve(9 * expected);
  }

  void add(const Vertex& a, const Vertex& b, const Vertex& c,
           const std::array<int, 4>& parent_nodes, int parent) {
    // The point is the weighted node average, so that interpolate() on the node positions gives
    // it back and spread_to_nodes keeps the moment (see the header); it equals the vertex mean.
    Vec3 x = Vec3::Zero();
    Weights w;
    for (int k = 0; k < 4; ++k) {
      w[k] = (a.w[k] + b.w[k] + c.w[k]) / 3.0;
      x += w[k] * at(nodes_, parent_nodes[k]);
    }
    const long id = out_.size();
    out_.x.insert(out_.x.end(), {x[0], x[1], x[2]});
    const double area = 0.5 * (b.p - a.p).cross(c.p - a.p).norm();
    out_.area.push_back(area);
    total_.add(area);
    out_.id.push_back(id);
    out_.parent.push_back(parent);
    out_.node.insert(out_.node.end(), parent_nodes.begin(), parent_nodes.end());
    out_.weight.insert(out_.weight.end(), w.begin(), w.end());
    if (keep_)
      for (const Vertex* v : {&a, &b, &c})
        out_.triangles.insert(out_.triangles.end(), {v->p[0], v->p[1], v->p[2]});

    bool low = false, high = false;
    for (const double e : {(b.p - a.p).norm(), (c.p - b.p).norm(), (a.p - c.p).norm()}) {
      min_edge_ = std::min(min_edge_, e);
      max_edge_ = std::max(max_edge_, e);
      low = low || e < 0.5 * h_ * (1 - kSlack);
      high = high || e > h_ * (1 + kSlack);
    }
    below_ += low;
    above_ += high;
  }

  void finish(long short_parent_edges) {
    IbPointStats& s = out_.stats;
    s.h = h_;
    s.points = out_.size();
    s.total_area = total_.value();
    s.min_edge = s.points > 0 ? min_edge_ : 0;
    s.max_edge = max_edge_;
    s.below_half_h = below_;
    s.above_h = above_;
    s.short_parent_edges = short_parent_edges;
  }

 private:
  IbPointSet& out_;
  std::span<const double> nodes_;
  double h_;
  bool keep_;
  Sum total_;
  double min_edge_ = std::numeric_limits<double>::infinity();
  double max_edge_ = 0;
  long below_ = 0, above_ = 0;
};

void check_h(double h) {
  UROSIM_CHECK(std::isfinite(h) && h > 0, "IB points: the target edge h = ", h,
               " cm must be a positive length (min(dx, dy, dz) of the fluid grid)");
}

void check_point_count(double points, double h, long max_points) {
  UROSIM_CHECK(points <= static_cast<double>(max_points), "IB points: h = ", h, " cm needs ",
               points, " points, above the limit of ", max_points,
               " (is h in cm? raise IbOptions::max_points if the count is meant)");
}

// One quad of the grid as a bilinear patch; corners (r, j), (r + 1, j), (r + 1, j + 1), (r, j + 1).
struct Bilinear {
  std::array<int, 4> n;
  Vec3 X[4];

  static Weights weights(double xi, double eta) {
    return {(1 - xi) * (1 - eta), xi * (1 - eta), xi * eta, (1 - xi) * eta};
  }
  Vec3 point(double xi, double eta) const {
    const Weights w = weights(xi, eta);
    return w[0] * X[0] + w[1] * X[1] + w[2] * X[2] + w[3] * X[3];
  }
  // Longest sides along xi and along eta (the iso-lines inside are no longer: header).
  double side_along() const { return std::max((X[1] - X[0]).norm(), (X[2] - X[3]).norm()); }
  double side_around() const { return std::max((X[3] - X[0]).norm(), (X[2] - X[1]).norm()); }

  // Longest diagonal of direction dir (0: (xi, eta) to (xi + a, eta + b); 1: (xi + a, eta) to
  // (xi, eta + b)) over the sub-quads; the diagonal vector is affine in the sub-quad's corner, so
  // its length is convex there and the longest is at one of the four corner sub-quads.
  double longest_diagonal(int ns, int nt, int dir) const {
    double longest = 0;
    for (const int i : {0, ns - 1})
      for (const int k : {0, nt - 1}) {
        const double xi0 = double(i) / ns, xi1 = double(i + 1) / ns;
        const double eta0 = double(k) / nt, eta1 = double(k + 1) / nt;
        const Vec3 d =
            dir == 0 ? point(xi1, eta1) - point(xi0, eta0) : point(xi1, eta0) - point(xi0, eta1);
        longest = std::max(longest, d.norm());
      }
    return longest;
  }
  int best_diagonal(int ns, int nt) const {
    return longest_diagonal(ns, nt, 0) <= longest_diagonal(ns, nt, 1) ? 0 : 1;
  }
};

class QuadGrid {
 public:
  QuadGrid(std::span<const double> nodes, int rings, int points)
      : nodes_(nodes), rings_(rings), points_(points) {}
  int gaps() const { return rings_ - 1; }
  int columns() const { return points_; }
  Bilinear quad(int r, int j) const {
    const int jn = (j + 1) % points_;
    Bilinear q{{r * points_ + j, (r + 1) * points_ + j, (r + 1) * points_ + jn, r * points_ + jn},
               {}};
    for (int k = 0; k < 4; ++k)
      q.X[k] = at(nodes_, q.n[k]);
    return q;
  }

 private:
  std::span<const double> nodes_;
  int rings_, points_;
};

}  // namespace

IbPointSet subdivide_quad_grid(std::span<const double> nodes, int rings, int points_per_ring,
                               double h, const IbOptions& options) {
  check_h(h);
  UROSIM_CHECK(rings >= 2, "IB points: a quad grid needs at least 2 rings, got ", rings);
  UROSIM_CHECK(points_per_ring >= 3, "IB points: a ring needs at least 3 points, got ",
               points_per_ring);
  UROSIM_CHECK(nodes.size() == 3ul * rings * points_per_ring, "IB points: ", nodes.size(),
               " position values for ", rings, " rings x ", points_per_ring,
               " points; expected 3 per node = ", 3ul * rings * points_per_ring);
  const QuadGrid grid(nodes, rings, points_per_ring);

  // 1. Counts from the longest edge of each gap and column; each surface edge is visited once
  // (the along edges of column j are the quads' first sides, the around edges of ring r their
  // last, plus the far ring).
  std::vector<int> ns(grid.gaps(), 1), nt(grid.columns(), 1);
  long short_edges = 0;
  auto tally = [&](double length) { short_edges += length < 0.5 * h * (1 - kSlack); };
  for (int r = 0; r < rings; ++r)
    for (int j = 0; j < points_per_ring; ++j) {
      const Bilinear q = grid.quad(std::min(r, grid.gaps() - 1), j);
      const bool last = r == grid.gaps();
      const double around = last ? (q.X[2] - q.X[1]).norm() : (q.X[3] - q.X[0]).norm();
      tally(around);
      nt[j] = std::max(nt[j], count_for(around, h));
      if (last) continue;
      const double along = (q.X[1] - q.X[0]).norm();
      tally(along);
      ns[r] = std::max(ns[r], count_for(along, h));
      const double area = 0.5 * ((q.X[1] - q.X[0]).cross(q.X[2] - q.X[0]).norm() +
                                 (q.X[2] - q.X[0]).cross(q.X[3] - q.X[0]).norm());
      const double longest = std::max(q.side_along(), q.side_around());
      const double shortest = std::min({(q.X[1] - q.X[0]).norm(), (q.X[2] - q.X[1]).norm(),
                                        (q.X[3] - q.X[2]).norm(), (q.X[0] - q.X[3]).norm()});
      UROSIM_CHECK(shortest > 0 && area > 1e-12 * longest * longest, "IB points: the quad at ring ",
                   r, ", column ", j, " is degenerate (area ", area,
                   " cm^2): two of its nodes coincide or it is flat");
    }

  // 2. Diagonals: raise the count of the longer sub-side of every quad whose best diagonal still
  // exceeds h, once per gap or column per sweep, until none does. Counts only grow, so this
  // terminates; the point limit stops a runaway h.
  auto sum = [](const std::vector<int>& v) {
    double s = 0;
    for (const int n : v)
      s += n;
    return s;
  };
  for (;;) {
    std::vector<char> raise_s(ns.size(), 0), raise_t(nt.size(), 0);
    bool any = false;
    for (int r = 0; r < grid.gaps(); ++r)
      for (int j = 0; j < grid.columns(); ++j) {
        const Bilinear q = grid.quad(r, j);
        const double d =
            std::min(q.longest_diagonal(ns[r], nt[j], 0), q.longest_diagonal(ns[r], nt[j], 1));
        if (d <= h) continue;
        any = true;
        // Raise the longer sub-side, unless that one would fall below h / 2 and the other not:
        // a column of 0.026 cm with h = 0.036 cm fits with more sub-rows (0.024 x 0.026 has a
        // 0.0355 cm diagonal), while halving the column would leave 0.013 cm.
        const double a = q.side_along() / ns[r], b = q.side_around() / nt[j];
        const bool a_ok = q.side_along() / (ns[r] + 1) >= 0.5 * h;
        const bool b_ok = q.side_around() / (nt[j] + 1) >= 0.5 * h;
        if (a_ok != b_ok ? a_ok : a >= b)
          raise_s[r] = 1;
        else
          raise_t[j] = 1;
      }
    if (!any) break;
    for (std::size_t r = 0; r < ns.size(); ++r)
      ns[r] += raise_s[r];
    for (std::size_t j = 0; j < nt.size(); ++j)
      nt[j] += raise_t[j];
    check_point_count(2 * sum(ns) * sum(nt), h, options.max_points);
  }
  const double expected = 2 * sum(ns) * sum(nt);
  check_point_count(expected, h, options.max_points);

  // 3. The points, quad by quad.
  IbPointSet out;
  out.node_count = rings * points_per_ring;
  PointWriter writer(out, nodes, h, options.keep_triangles, static_cast<long>(expected));
  std::vector<Vertex> v;
  for (int r = 0; r < grid.gaps(); ++r)
    for (int j = 0; j < grid.columns(); ++j) {
      const Bilinear q = grid.quad(r, j);
      const int a_n = ns[r], b_n = nt[j];
      const int dir = q.best_diagonal(a_n, b_n);
      v.resize(std::size_t(a_n + 1) * (b_n + 1));
      for (int a = 0; a <= a_n; ++a)
        for (int b = 0; b <= b_n; ++b) {
          const double xi = double(a) / a_n, eta = double(b) / b_n;
          v[a * (b_n + 1) + b] = {q.point(xi, eta), Bilinear::weights(xi, eta)};
        }
      const int parent = r * points_per_ring + j;
      for (int a = 0; a < a_n; ++a)
        for (int b = 0; b < b_n; ++b) {
          const Vertex& c00 = v[a * (b_n + 1) + b];
          const Vertex& c01 = v[a * (b_n + 1) + b + 1];
          const Vertex& c10 = v[(a + 1) * (b_n + 1) + b];
          const Vertex& c11 = v[(a + 1) * (b_n + 1) + b + 1];
          if (dir == 0) {
            writer.add(c00, c10, c11, q.n, parent);
            writer.add(c00, c11, c01, q.n, parent);
          } else {
            writer.add(c00, c10, c01, q.n, parent);
            writer.add(c10, c11, c01, q.n, parent);
          }
        }
    }
  writer.finish(short_edges);
  out.counts_along = std::move(ns);
  out.counts_around = std::move(nt);
  return out;
}

IbPointSet subdivide_triangles(std::span<const double> nodes,
                               std::span<const std::array<int, 3>> triangles, double h,
                               const IbOptions& options) {
  check_h(h);
  UROSIM_CHECK(nodes.size() % 3 == 0, "IB points: ", nodes.size(),
               " position values is not 3 per node");
  const int node_count = static_cast<int>(nodes.size() / 3);

  // Counts per triangle from its longest edge; short edges counted once per distinct edge.
  std::vector<int> k(triangles.size());
  std::unordered_set<std::uint64_t> short_edges;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    for (const int n : tri)
      UROSIM_CHECK(n >= 0 && n < node_count, "IB points: triangle ", t, " names node ", n,
                   ", outside [0, ", node_count, ")");
    double longest = 0;
    for (int e = 0; e < 3; ++e) {
      const int p = tri[e], q = tri[(e + 1) % 3];
      const double length = (at(nodes, q) - at(nodes, p)).norm();
      longest = std::max(longest, length);
      if (length < 0.5 * h * (1 - kSlack))
        short_edges.insert((std::uint64_t(std::min(p, q)) << 32) | std::uint32_t(std::max(p, q)));
    }
    const Vec3 a = at(nodes, tri[0]);
    const double area = 0.5 * (at(nodes, tri[1]) - a).cross(at(nodes, tri[2]) - a).norm();
    UROSIM_CHECK(area > 1e-12 * longest * longest, "IB points: triangle ", t, " (nodes ", tri[0],
                 ", ", tri[1], ", ", tri[2], ") is degenerate (area ", area, " cm^2)");
    k[t] = count_for(longest, h);
  }
  if (options.uniform_triangle_count && !k.empty())
    std::fill(k.begin(), k.end(), *std::max_element(k.begin(), k.end()));
  double expected = 0;
  for (const int n : k)
    expected += double(n) * n;
  check_point_count(expected, h, options.max_points);

  IbPointSet out;
  out.node_count = node_count;
  PointWriter writer(out, nodes, h, options.keep_triangles, static_cast<long>(expected));
  std::vector<Vertex> v;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    const std::array<int, 4> parent_nodes = {tri[0], tri[1], tri[2], tri[0]};
    const Vec3 A = at(nodes, tri[0]), B = at(nodes, tri[1]), C = at(nodes, tri[2]);
    const int n = k[t];
    // Vertex (i, j), i + j <= n, at barycentric (1 - (i + j) / n, i / n, j / n); row i holds
    // n + 1 - i vertices.
    auto index = [n](int i, int j) { return i * (n + 1) - i * (i - 1) / 2 + j; };
    v.resize(std::size_t(n + 1) * (n + 2) / 2);
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const double l1 = double(i) / n, l2 = double(j) / n, l0 = 1 - l1 - l2;
        v[index(i, j)] = {l0 * A + l1 * B + l2 * C, {l0, l1, l2, 0.0}};
      }
    // n^2 triangles similar to the parent and with its orientation: "up" (i, j), (i + 1, j),
    // (i, j + 1) and "down" (i + 1, j), (i + 1, j + 1), (i, j + 1).
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        writer.add(v[index(i, j)], v[index(i + 1, j)], v[index(i, j + 1)], parent_nodes,
                   static_cast<int>(t));
        if (i + j + 2 <= n)
          writer.add(v[index(i + 1, j)], v[index(i + 1, j + 1)], v[index(i, j + 1)], parent_nodes,
                     static_cast<int>(t));
      }
  }
  writer.finish(static_cast<long>(short_edges.size()));
  out.counts_per_triangle = std::move(k);
  return out;
}

void interpolate(const IbPointSet& points, std::span<const double> node_values,
                 std::span<double> point_values) {
  UROSIM_CHECK(node_values.size() == 3ul * points.node_count,
               "IB interpolate: ", node_values.size(),
               " node values; expected 3 per node = ", 3ul * points.node_count);
  UROSIM_CHECK(point_values.size() == 3ul * points.size(), "IB interpolate: room for ",
               point_values.size(), " point values; expected 3 per point = ", 3 * points.size());
  const long n = points.size();
  for (long p = 0; p < n; ++p) {
    double v[3] = {0, 0, 0};
    for (int s = 0; s < 4; ++s) {
      const double w = points.weight[4 * p + s];
      const int k = points.node[4 * p + s];
      for (int d = 0; d < 3; ++d)
        v[d] += w * node_values[3 * k + d];
    }
    for (int d = 0; d < 3; ++d)
      point_values[3 * p + d] = v[d];
  }
}

void spread_to_nodes(const IbPointSet& points, std::span<const double> point_forces,
                     std::span<double> node_forces) {
  UROSIM_CHECK(point_forces.size() == 3ul * points.size(), "IB spread: ", point_forces.size(),
               " point forces; expected 3 per point = ", 3 * points.size());
  UROSIM_CHECK(node_forces.size() == 3ul * points.node_count, "IB spread: room for ",
               node_forces.size(), " node forces; expected 3 per node = ", 3ul * points.node_count);
  std::fill(node_forces.begin(), node_forces.end(), 0.0);
  const long n = points.size();
  for (long p = 0; p < n; ++p)
    for (int s = 0; s < 4; ++s) {
      const double w = points.weight[4 * p + s];
      const int k = points.node[4 * p + s];
      for (int d = 0; d < 3; ++d)
        node_forces[3 * k + d] += w * point_forces[3 * p + d];
    }
}

std::string describe(const IbPointStats& s) {
  std::string line =
      cat(s.points, " IB points, area ", s.total_area, " cm^2, sub-triangle edges ", s.min_edge,
          "..", s.max_edge, " cm against [", 0.5 * s.h, ", ", s.h, "] (h = ", s.h, " cm)");
  if (s.below_half_h > 0)
    line += cat("; lower bound fails for ", s.below_half_h, " sub-triangles (shortest edge ",
                s.h > 0 ? s.min_edge / (0.5 * s.h) : 0.0, " of h/2; ", s.short_parent_edges,
                " surface edges are shorter than h/2)");
  if (s.above_h > 0)
    line += cat("; upper bound fails for ", s.above_h, " sub-triangles (longest edge ",
                s.h > 0 ? s.max_edge / s.h : 0.0, " of h)");
  return line;
}

}  // namespace urosim::geometry
