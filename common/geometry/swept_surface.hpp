#pragma once
/// A cross-section swept along a centre line: rings of inner (lumen) and outer contour points at
/// chosen arc lengths, each ring in the plane normal to the line, placed by the rotation-minimising
/// frame (thesis 4.2.1-4.2.2: a constant section extruded along the CT centre line with a fixed
/// spacing). The solid's mesh generator fills the wall between the contours; the lumen quads carry
/// the immersed-boundary points.
#include <Eigen/Core>

#include <array>
#include <vector>

#include "common/geometry/centerline.hpp"
#include "common/geometry/cross_section.hpp"

namespace urosim::geometry {

/// Rings k = 0..rings()-1 along the line, points j = 0..points()-1 around each contour. Node index
/// of (ring k, point j) in the flat, ring-major lists: k * points() + j.
class SweptSurface {
 public:
  /// Sweeps `section` along `line` with rings at `ring_arc_lengths` (cm, strictly increasing, in
  /// [0, line.length()], at least 2) and `points` per contour sampled as section.sampling().
  /// @throws InputError for a bend tighter than the section's outer extent (with its arc length),
  /// rings out of order or off the line, or fewer than 3 points.
  SweptSurface(const CrossSection& section, const Centerline& line,
               std::vector<double> ring_arc_lengths, int points);
  /// The same with an explicit sampling of the section.
  SweptSurface(const CrossSection& section, const Centerline& line,
               std::vector<double> ring_arc_lengths, int points, Sampling sampling);

  /// Arc lengths 0, L/m, ..., L of m + 1 equally spaced rings, m the fewest intervals no longer
  /// than `element_size` (the longitudinal element size, cm; 0.7 cm in Table 4.1).
  /// @throws InputError when element_size <= 0 or length <= 0.
  static std::vector<double> uniform_rings(double length, double element_size);

  int rings() const { return static_cast<int>(arc_.size()); }
  int points() const { return static_cast<int>(section_.inner.size()); }
  /// Flat index of (ring k, point j), j taken modulo points() (the contours are periodic).
  int index(int k, int j) const { return k * points() + (j % points() + points()) % points(); }

  double arc_length(int k) const { return arc_[k]; }  ///< cm along the line
  const Frame& frame(int k) const { return frames_[k]; }
  /// The section-plane points (cm) every ring places.
  const SectionPoints& section_points() const { return section_; }

  /// 3D position of lumen point j of ring k (cm).
  Eigen::Vector3d inner(int k, int j) const { return inner_[index(k, j)]; }
  /// 3D position of outer point j of ring k (cm).
  Eigen::Vector3d outer(int k, int j) const { return outer_[index(k, j)]; }
  /// The intermediate layer at wall fraction `t` in [0, 1] (0: lumen, 1: outer): the linear blend
  /// of the section points, placed in ring k's frame.
  Eigen::Vector3d layer(int k, int j, double t) const {
    return frames_[k].place(section_.layer((j % points() + points()) % points(), t));
  }

  /// All lumen points, ring-major (index(k, j)).
  const std::vector<Eigen::Vector3d>& lumen_points() const { return inner_; }
  /// All outer points, ring-major.
  const std::vector<Eigen::Vector3d>& outer_points() const { return outer_; }
  /// The lumen surface as (rings() - 1) x points() quads, periodic around the contour, each
  /// (k, j), (k, j+1), (k+1, j+1), (k+1, j) as flat indices: counter-clockwise seen from inside
  /// the wall, so the normal points out of the lumen into the wall.
  std::vector<std::array<int, 4>> lumen_quads() const;

 private:
  std::vector<double> arc_;
  std::vector<Frame> frames_;
  SectionPoints section_;
  std::vector<Eigen::Vector3d> inner_, outer_;
};

}  // namespace urosim::geometry
