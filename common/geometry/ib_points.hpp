#pragma once
/// Immersed-boundary points on the lumen (thesis 4.3.1, errata "IB point spacing"): a conforming
/// subdivision of the lumen surface into sub-triangles whose edges lie in [h/2, h], h the smallest
/// fluid cell size; one point per sub-triangle at its centroid, carrying its area, a stable id and
/// interpolation weights to the surface nodes. Positions and velocities go from nodes to points
/// with the weights, forces from points to nodes with the same weights (the transpose).
///
/// The subdivision rule (quad grid):
/// - Counts. Ring gap r (between rings r and r + 1) has one count n_s[r] and point column j one
///   count n_theta[j]; quad (r, j) is cut into n_s[r] x n_theta[j] sub-quads, uniform in its
///   bilinear parameters (xi along, eta around), and each sub-quad into two sub-triangles by one
///   diagonal. The counts belong to gaps and columns, not quads, and a bilinear patch is linear
///   along its edges, so both quads sharing an edge put the same vertices on it: conforming.
/// - Sides. n = max(1, ceil(L / h)) with L the longest edge of the gap (or column). Then L / n <=
/// h,
///   and L / n > h / 2 whenever L > h (n >= 2 and n < L / h + 1, so L / n > hL / (L + h) > h / 2);
///   for h / 2 <= L <= h, n = 1 and L / n = L. An edge shorter than h / 2 meets the lower bound
///   with no n: it gets n = 1 and is counted (short_parent_edges). Inside a quad the sub-sides lie
///   on straight iso-lines (a bilinear patch is doubly ruled) whose length is a convex function of
///   the other parameter, so they are no longer than the longer of the two parallel edges.
/// - Diagonals. A sub-quad's diagonal is longer than its sides (sqrt(2) h for a square of side h),
///   so sides <= h is not enough. The diagonal vector of the sub-quad at (xi, eta) is affine in
///   (xi, eta), so the longest diagonal of a quad is at one of its four corner sub-quads: each quad
///   takes the diagonal direction whose longest instance is shorter, and while that exceeds h the
///   count of its longer sub-side (its gap's or its column's) goes up by one, or of the shorter
///   one when only that keeps its sub-side at least h / 2. Every sub-triangle
///   edge, diagonals included, ends at most h (exactly, up to rounding: the check allows 1e-12 h).
/// - What is then out of reach is the lower bound, and it is reported, not hidden: shortening a
///   diagonal may take sides below h / 2 (a square cell of side L in (0.894 h, h] needs 2 x 2,
///   sides L / 2; no pair of counts meets both bounds), and one count cannot keep a gap whose edges
///   differ by more than 2x in range. `below_half_h` counts the sub-triangles with an edge below h
///   / 2 and `min_edge` says by how much.
///
/// Triangles (subdivide_triangles): triangle t is cut into k_t^2 triangles similar to it, with
/// k_t = max(1, ceil(longest edge / h)), so every edge is the parent's / k_t <= h; the lower bound
/// fails where the shortest edge is below k_t h / 2 (counted). Neighbours with different k_t leave
/// hanging vertices (not conforming) unless `uniform_triangle_count` gives all triangles the
/// largest k; the areas tile each flat parent exactly either way. Similar subdivision keeps a
/// sliver's aspect ratio, so for a swept mesh (whose lumen quads the tetrahedra cut into slivers)
/// use the quad grid: on the tests' lumen the triangles cost 7x the points of the quads.
///
/// The areas: each point's is its flat sub-triangle's, so on planar quads (and flat triangles) they
/// sum to the surface's area exactly; on a curved bilinear quad the sum is the area of the flat
/// sub-triangles, which tends to the patch's at second order in h.
#include <array>
#include <span>
#include <string>
#include <vector>

namespace urosim::geometry {

/// What a subdivision achieved against its target h.
struct IbPointStats {
  double h = 0;           ///< target sub-triangle edge (cm): min(dx, dy, dz) of the fluid grid
  long points = 0;        ///< point count, which is the immersed boundary's cost
  double total_area = 0;  ///< sum of the point areas (cm^2), compensated summation
  double min_edge = 0;    ///< shortest sub-triangle edge, diagonals included (cm)
  double max_edge = 0;    ///< longest sub-triangle edge, diagonals included (cm)
  long below_half_h = 0;  ///< sub-triangles with an edge shorter than h / 2: the lower bound fails
  long above_h = 0;       ///< sub-triangles with an edge longer than h (0 by construction)
  long short_parent_edges = 0;  ///< surface edges shorter than h / 2: no count meets the bound
};

/// The immersed-boundary points of a surface. Point p's values are contiguous: x[3p..3p+2],
/// node[4p..4p+3], weight[4p..4p+3].
struct IbPointSet {
  int node_count = 0;              ///< nodes of the parent surface (sizes the node arrays below)
  std::vector<double> x;           ///< centroid of each sub-triangle, 3 per point (cm)
  std::vector<double> area;        ///< area of each sub-triangle (cm^2)
  std::vector<long> id;            ///< stable id: the generation order below, 0..points-1
  std::vector<int> parent;         ///< the parent quad (r * points_per_ring + j) or triangle
  std::vector<int> node;           ///< 4 parent nodes per point
  std::vector<double> weight;      ///< 4 weights per point, >= 0, summing to 1; unused slots are 0
  std::vector<int> counts_along;   ///< quad grid: n_s per ring gap (rings - 1 values)
  std::vector<int> counts_around;  ///< quad grid: n_theta per point column (points_per_ring)
  std::vector<int> counts_per_triangle;  ///< triangles: k per parent triangle
  /// With keep_triangles: the three vertices of each sub-triangle, 9 per point (cm), for output
  /// (ParaView) and independent checks; empty otherwise.
  std::vector<double> triangles;
  IbPointStats stats;

  long size() const { return static_cast<long>(area.size()); }
};

struct IbOptions {
  bool keep_triangles = false;          ///< fill IbPointSet::triangles
  bool uniform_triangle_count = false;  ///< triangles: one k for all (conforming)
  /// A subdivision that would exceed this many points is an InputError (an h in the wrong unit
  /// would otherwise exhaust memory); about 90 bytes per point.
  long max_points = 50'000'000;
};

/// Subdivides a structured lumen grid: `rings` cross-sections of `points_per_ring` nodes each,
/// node (r, j) at index r * points_per_ring + j, periodic around (column j joins j + 1 mod
/// points_per_ring), open along. Quad (r, j) has corners (r, j), (r + 1, j), (r + 1, j + 1),
/// (r, j + 1): bilinear, xi from ring r to r + 1, eta from column j to j + 1.
/// Points come quad by quad (r outer, j inner), inside a quad by sub-row along xi, then sub-column
/// along eta, two triangles per sub-quad; that order is the id. Weights are bilinear: each vertex
/// of a sub-triangle is X(xi, eta) = sum_k N_k(xi, eta) X_k and the point takes the mean of its
/// three vertices' N_k, so it is exactly the flat sub-triangle's centroid (not the image of the
/// parametric centroid, which differs by the xi eta term on a non-parallelogram quad).
/// @param nodes  node positions, 3 per node (cm)
/// @param h      target edge (cm), > 0
/// @throws InputError for rings < 2, points_per_ring < 3, a size mismatch, a bad h, a degenerate
///   quad (named by ring and column), or more than options.max_points points.
IbPointSet subdivide_quad_grid(std::span<const double> nodes, int rings, int points_per_ring,
                               double h, const IbOptions& options = {});

/// Subdivides a triangulated surface (for example the lumen faces of extract_boundary_faces).
/// Weights are barycentric (3 used slots; the fourth repeats the first node with weight 0). Points
/// come triangle by triangle in input order.
/// @throws InputError for a node index out of range, a degenerate triangle (named), a bad h, or
/// more
///   than options.max_points points.
IbPointSet subdivide_triangles(std::span<const double> nodes,
                               std::span<const std::array<int, 3>> triangles, double h,
                               const IbOptions& options = {});

/// Point values from node values: v_p = sum_k w_pk V_k, for positions and velocities alike.
/// Interpolating the node positions gives back IbPointSet::x (to rounding); a field linear in
/// position is reproduced exactly, since the weights sum to 1 and average the positions.
/// @param node_values   3 per node (node_count nodes)
/// @param point_values  3 per point, overwritten
void interpolate(const IbPointSet& points, std::span<const double> node_values,
                 std::span<double> point_values);

/// Node forces from point forces with the same weights (the transpose): F_k = sum_p w_pk f_p.
///
/// Total force is kept: sum_k F_k = sum_p f_p sum_k w_pk = sum_p f_p.
/// The moment about any point c is kept when the points sit at the weighted average of the
/// nodes, x_p = sum_k w_pk X_k: then
///   sum_k (X_k - c) x F_k = sum_p (sum_k w_pk X_k - c sum_k w_pk) x f_p = sum_p (x_p - c) x f_p.
/// That holds by construction when the point positions come from interpolate() on the same node
/// positions, on planar and non-planar quads alike; a point placed anywhere else is off by
/// sum_p (x_p - sum_k w_pk X_k) x f_p. The transfer is also power-consistent: with velocities
/// interpolated the same way, sum_k F_k . V_k = sum_p f_p . v_p.
/// @param point_forces  3 per point (dyn)
/// @param node_forces   3 per node (dyn), overwritten
void spread_to_nodes(const IbPointSet& points, std::span<const double> point_forces,
                     std::span<double> node_forces);

/// One line for logs and summaries: count, area, edge range against [h/2, h], and which bound
/// fails for how many sub-triangles.
std::string describe(const IbPointStats& stats);

}  // namespace urosim::geometry
