#pragma once
/// The ureter's cross-section: a lumen (inner) contour inside an outer contour, in the section
/// plane (u, v in cm) around the section centre (0, 0), where the centre line passes. The stellate
/// lumen is thesis section 1.5.2 (Woodburne: a five-pointed star, 2 mm^2 open at full diuresis);
/// the outer radius 0.25 cm is the one Eq 5.41 uses (errata.md, chapter 4). Contours may also come
/// from CSV (the thesis digitised Hammersen's section, 4.2.1).
#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

namespace urosim {
class Node;
}

namespace urosim::geometry {

/// How a contour pair becomes points. Point k of the inner and point k of the outer contour form
/// the structured wall mesh's radial line k.
enum class Sampling {
  /// Rays at the angles 2 pi k / n from the centre; inner point k and outer point k are where ray
  /// k crosses each contour. Needs both contours star-shaped about the centre (analytic ones are).
  equal_angle,
  /// Inner points at equal arc length along the lumen; outer points where the rays from the centre
  /// through them cross the outer contour. Evens out the lumen spacing (the star's flanks are
  /// longer than its tips and valleys) at the cost of the outer spacing. Needs star-shaped
  /// contours.
  lumen_arc_length,
  /// Each contour at equal arc length on its own, both starting where the ray along +u first
  /// crosses it: works for any simple contour, but point k of inner and outer are on the same ray
  /// only where the shapes agree.
  arc_length,
};

/// One closed, simple, counter-clockwise contour around the section centre (0, 0) (cm).
/// Either analytic, r(theta) = r0 (1 + d cos(n theta)) (a circle when d = 0), or a polygon.
class Contour {
 public:
  /// A circle of `radius` (cm) about the centre.
  static Contour circle(double radius);
  /// The stellate lumen: r(theta) = r0 (1 + d cos(n theta)), n = `points` tips, r0 = `mean_radius`
  /// (cm), d = `depth` in [0, 1). This is the lowest Fourier mode with n-fold symmetry: its area is
  /// pi r0^2 (1 + d^2 / 2) in closed form and every ray from the centre crosses it once, so the
  /// wall can be meshed along rays. The first tip is on the +u axis.
  static Contour star(int points, double mean_radius, double depth);
  /// The mean radius r0 (cm) of the star of `depth` whose area is `area` (cm^2).
  static double star_mean_radius(double area, double depth);
  /// A polygon through `vertices` (cm), checked: at least 3 points, finite, no duplicate
  /// consecutive points, closed (a repeated first point is dropped; an implicit closing gap may not
  /// exceed 3 times the longest other edge), simple (no two edges cross or touch), the centre
  /// (0, 0) inside; a clockwise polygon is reversed. `source` names it in messages (the file).
  /// @throws InputError naming `source`, the failed check and what is accepted.
  static Contour polygon(std::vector<Eigen::Vector2d> vertices, const std::string& source);
  /// A polygon read from CSV: one "u, v" per line (cm; commas or blanks), '#' starts a comment.
  /// @throws InputError naming the file (and line) for a missing file, a bad line, or a failed
  /// polygon check.
  static Contour read_csv(const std::filesystem::path& file);

  bool analytic() const { return vertices_.empty(); }
  /// The file (or "star", "circle") the contour came from, for messages.
  const std::string& source() const { return source_; }
  /// One line: "5-point star (mean radius 0.0768 cm, depth 0.4)".
  std::string describe() const;

  double area() const;               ///< enclosed area, cm^2 (exact for the analytic shapes)
  double perimeter() const;          ///< cm (analytic: Gauss-Legendre quadrature to round-off)
  Eigen::Vector2d centroid() const;  ///< area centroid, cm ((0, 0) for the analytic shapes)
  double max_radius() const;         ///< largest distance from the centre, cm
  /// True when every ray from the centre crosses the contour once.
  bool star_shaped() const;
  /// True when `p` (cm) is strictly inside.
  bool contains(const Eigen::Vector2d& p) const;

  /// Where the ray from the centre at angle `theta` (rad, from +u towards +v) crosses the contour;
  /// the nearest crossing if the contour is not star-shaped.
  Eigen::Vector2d at_angle(double theta) const;
  /// The point at arc length `s` (cm, taken modulo the perimeter) counter-clockwise from the first
  /// crossing of the +u ray.
  Eigen::Vector2d at_arc_length(double s) const;
  /// Analytic shapes: the radius r(theta) (cm); polygons: |at_angle(theta)|.
  double radius(double theta) const;
  /// Vertices of a polygon; `n` points at equal angle for an analytic shape.
  std::vector<Eigen::Vector2d> polyline(int n) const;

 private:
  Contour() = default;
  double speed(double theta) const;        // |d point / d theta| of the analytic shape
  double arc_to(double theta) const;       // arc length from theta = 0, analytic shapes
  double theta_at(double s) const;         // inverse of arc_to, s in [0, perimeter]
  int lobes_ = 0;                          // 0 for a circle
  double r0_ = 0, depth_ = 0;              // analytic shape
  std::vector<double> panel_arc_;          // analytic: arc length at the panel boundaries
  std::vector<Eigen::Vector2d> vertices_;  // polygon, counter-clockwise
  std::vector<double> cumulative_;         // polygon: arc length at each vertex
  double arc_origin_ = 0;                  // polygon: arc length of the +u ray's crossing
  double perimeter_ = 0;
  std::string source_;
};

/// Points of both contours for a wall mesh: inner[k] and outer[k] belong together (Sampling).
struct SectionPoints {
  std::vector<Eigen::Vector2d> inner;  ///< lumen, counter-clockwise, cm
  std::vector<Eigen::Vector2d> outer;  ///< outer contour, counter-clockwise, cm
  /// The point a fraction `t` in [0, 1] of the way from inner[k] (t = 0) to outer[k] (t = 1): the
  /// intermediate layers through the wall (on the same ray for the ray samplings).
  Eigen::Vector2d layer(int k, double t) const { return (1.0 - t) * inner[k] + t * outer[k]; }
};

/// A lumen contour strictly inside an outer contour.
class CrossSection {
 public:
  /// @throws InputError naming both sources when the inner contour is not strictly inside the
  /// outer one (they cross or touch, or it lies outside).
  CrossSection(Contour inner, Contour outer, Sampling sampling = Sampling::equal_angle);

  /// A `points`-tip star (3..6) of lumen area `lumen_area` (cm^2) and `depth` in [0, 1), inside a
  /// circle of `outer_radius` (cm). The default is the thesis's lumen at full diuresis.
  static CrossSection star(int points = 5, double lumen_area = 0.02, double depth = 0.4,
                           double outer_radius = 0.25);
  /// A circular lumen of `lumen_radius` inside a circle of `outer_radius` (cm).
  static CrossSection circle(double lumen_radius, double outer_radius = 0.25);

  /// Reads a scene block (all keys optional):
  ///   shape: star | circle | csv          (star)
  ///   points: 3..6                        (5; star only)
  ///   lumen_area: 2 mm2 | lumen_radius: .. (2 mm2; star: r0 is the mean radius; not for csv)
  ///   depth: 0.4                          (star only; relative, in [0, 1); the thesis gives none)
  ///   outer_radius: 0.25 cm               (not with outer_csv)
  ///   inner_csv: lumen.csv                (csv: required)
  ///   outer_csv: wall.csv                 (csv: optional; else a circle of outer_radius)
  ///   sampling: equal_angle | lumen_arc_length | arc_length   (equal_angle)
  /// Relative file names are taken from `base_dir` (the scene's folder). Calls node.done().
  /// @throws InputError naming the key and what is accepted.
  static CrossSection from_scene(const Node& node, const std::filesystem::path& base_dir = {});

  const Contour& inner() const { return inner_; }
  const Contour& outer() const { return outer_; }
  Sampling sampling() const { return sampling_; }
  double lumen_area() const { return inner_.area(); }                 ///< cm^2
  double wall_area() const { return outer_.area() - inner_.area(); }  ///< cm^2
  /// Largest distance of the outer contour from the centre (cm): what a bend must clear.
  double outer_extent() const { return outer_.max_radius(); }
  /// One line for logs and summaries.
  std::string describe() const;

  /// `n` >= 3 points per contour with the section's own sampling.
  SectionPoints points(int n) const { return points(n, sampling_); }
  /// `n` >= 3 points per contour.
  /// @throws InputError naming the contour's file when a ray sampling meets a contour that is not
  /// star-shaped about the centre.
  SectionPoints points(int n, Sampling sampling) const;

 private:
  Contour inner_, outer_;
  Sampling sampling_;
};

/// Shoelace area of a closed polygon (cm^2; positive when counter-clockwise).
double polygon_area(const std::vector<Eigen::Vector2d>& p);

/// Even-odd test of p against the closed polygon v.
bool inside_polygon(const std::vector<Eigen::Vector2d>& v, const Eigen::Vector2d& p);
/// Perimeter of a closed polygon (cm).
double polygon_perimeter(const std::vector<Eigen::Vector2d>& p);

}  // namespace urosim::geometry
