#pragma once
/// The ureter's centre line: a smooth curve through given points (cm), parameterised by arc length,
/// with rotation-minimising frames. The thesis took its line from the CT model in Mimics (4.2.1)
/// and swept a constant cross-section along it; configs/geometry/centerline_default.csv
/// approximates that line.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <filesystem>
#include <string>
#include <vector>

namespace urosim::geometry {

/// An orthonormal, right-handed frame on the centre line: u x v = tangent. The cross-section's
/// (u, v) coordinates are placed along `u` and `v`.
struct Frame {
  Eigen::Vector3d position;  ///< point on the centre line, cm
  Eigen::Vector3d tangent;   ///< unit tangent, towards increasing arc length
  Eigen::Vector3d u;         ///< unit, normal to the tangent: the section's u axis
  Eigen::Vector3d v;         ///< tangent x u: the section's v axis
  /// The 3D point of section coordinates `uv` (cm).
  Eigen::Vector3d place(const Eigen::Vector2d& uv) const {
    return position + uv.x() * u + uv.y() * v;
  }
};

/// The tightest bend of a centre line.
struct Bend {
  double arc_length = 0;  ///< where it is, cm from the first point
  double radius = 0;      ///< its radius of curvature, cm (infinite on a straight line)
};

/// An interpolating cubic spline through the points, in chord-length parameter, C2, with each end's
/// derivative taken from the quartic through the five end points (so straight ends stay exactly
/// straight, and a circle is reproduced to O(h^4) in position and O(h^2) in curvature up to the
/// ends). Arc length is
/// tabulated per piece by adaptive Gauss-Legendre quadrature and inverted by Newton's method.
/// Frames: the double reflection method of Wang, Juttler, Zheng and Liu (2008), "Computation of
/// rotation minimizing frames", ACM TOG 27(1), art. 2, on 16 steps per spline piece: no twist
/// about the tangent, a fourth-order approximation of parallel transport.
class Centerline {
 public:
  /// `points` (cm), at least 4, no two consecutive ones equal. `source` names the line in messages
  /// (the file). The first frame's u is `u_hint` projected normal to the first tangent (another
  /// axis if the hint is nearly tangent): along z with the default hint, u = +x and v = +y.
  /// @throws InputError naming `source` for too few, non-finite or duplicate consecutive points.
  explicit Centerline(std::vector<Eigen::Vector3d> points,
                      const std::string& source = "centre line",
                      const Eigen::Vector3d& u_hint = Eigen::Vector3d::UnitX());
  /// Reads "x, y, z" per line (cm; commas or blanks), '#' starts a comment.
  /// @throws InputError naming the file (and line) for a missing file or a bad line, and as above.
  /// The straight line from the origin along +z, `length` cm: collinear points, so the spline is
  /// the line itself and its arc length exact to round-off.
  /// @throws InputError for a length that is not > 0.
  static Centerline straight(double length);
  static Centerline read_csv(const std::filesystem::path& file,
                             const Eigen::Vector3d& u_hint = Eigen::Vector3d::UnitX());

  const std::string& source() const { return source_; }
  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  double length() const { return arc_.back(); }  ///< cm

  /// Position at arc length `s` (cm, clamped to [0, length]).
  Eigen::Vector3d position(double s) const;
  /// Unit tangent at arc length `s`.
  Eigen::Vector3d tangent(double s) const;
  /// Curvature at `s` (1/cm).
  double curvature(double s) const;
  /// The rotation-minimising frame at `s`.
  Frame frame(double s) const;

  /// The smallest radius of curvature along the line and where it is (sampled on 32 points per
  /// spline piece, refined by golden-section search).
  Bend tightest_bend() const;
  /// Refuses a bend in which the swept wall would fold onto itself: a radius of curvature not above
  /// `margin` x `outer_radius` (cm), the wall's largest distance from the line.
  /// @throws InputError "centerline.csv: bend of radius 0.18 cm at arc length 7.42 cm is tighter
  /// than the wall's outer radius 0.25 cm; accepted: radius of curvature > 0.25 cm".
  void check_bends(double outer_radius, double margin = 1.0) const;

 private:
  struct Piece {  // x(tau) = a + b tau + c tau^2 + d tau^3, tau in [0, h]
    Eigen::Vector3d a, b, c, d;
    double h = 0;
    int panels = 1;  // Gauss-Legendre panels that integrate its speed to round-off
  };
  struct Locus {
    int piece;
    double tau;
  };
  Locus locate(double s) const;                          // arc length -> spline point
  double piece_arc(const Piece& p, double tau) const;    // arc length from tau = 0
  Eigen::Vector3d d1(const Piece& p, double tau) const;  // dx/dtau
  double curvature_at(const Piece& p, double tau) const;
  std::vector<Eigen::Vector3d> points_;
  std::vector<Piece> pieces_;
  std::vector<double> arc_;    // arc length at each point
  std::vector<double> rmf_s_;  // frames tabulated along s
  std::vector<Frame> rmf_;
  std::string source_;
};

}  // namespace urosim::geometry
