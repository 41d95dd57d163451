#include "common/geometry/wall_motion.hpp"

#include <cmath>

#include "common/error.hpp"

namespace urosim::geometry {

PeristalticWave::PeristalticWave(double mean_radius, double amplitude_ratio, double wavelength,
                                 double speed)
    : a_(mean_radius), phi_(amplitude_ratio), lambda_(wavelength), c_(speed) {
  UROSIM_CHECK(a_ > 0 && lambda_ > 0, "peristaltic wave: mean_radius ", a_, " cm and wavelength ",
               lambda_, " cm must be > 0");
  UROSIM_CHECK(phi_ > 0 && phi_ < 1, "peristaltic wave: amplitude_ratio ", phi_,
               " must lie in (0, 1) (1 closes the lumen)");
  UROSIM_CHECK(c_ != 0, "peristaltic wave: speed must not be 0");
}

double PeristalticWave::radius(double s, double t) const {
  return a_ * (1 + phi_ * std::sin(2 * M_PI * (s - c_ * t) / lambda_));
}
double PeristalticWave::rate(double s, double t) const {
  return -a_ * phi_ * 2 * M_PI * c_ / lambda_ * std::cos(2 * M_PI * (s - c_ * t) / lambda_);
}
double PeristalticWave::slope(double s, double t) const {
  return a_ * phi_ * 2 * M_PI / lambda_ * std::cos(2 * M_PI * (s - c_ * t) / lambda_);
}
double PeristalticWave::max_rate() const {
  return a_ * phi_ * 2 * M_PI * std::abs(c_) / lambda_;
}
double PeristalticWave::max_slope() const {
  return a_ * phi_ * 2 * M_PI / lambda_;
}

TravellingContraction::TravellingContraction(double rest_radius, double depth, double length,
                                             double speed, double start)
    : a_(rest_radius), depth_(depth), length_(length), c_(speed), start_(start) {
  UROSIM_CHECK(a_ > 0 && length_ > 0, "contraction: radius ", a_, " cm and length ", length_,
               " cm must be > 0");
  UROSIM_CHECK(depth_ > 0 && depth_ < 1, "contraction: depth ", depth_,
               " must lie in (0, 1) (a share of the radius; 1 closes the lumen)");
}

double TravellingContraction::radius(double s, double t) const {
  const double xi = (s - start_ - c_ * t) / length_;
  if (std::abs(xi) >= 0.5) return a_;
  const double b = std::cos(M_PI * xi);
  return a_ * (1 - depth_ * b * b);
}
double TravellingContraction::bump_derivative(double s, double t) const {
  const double xi = (s - start_ - c_ * t) / length_;
  return std::abs(xi) >= 0.5 ? 0.0 : -M_PI * std::sin(2 * M_PI * xi);
}
double TravellingContraction::rate(double s, double t) const {
  return -a_ * depth_ * bump_derivative(s, t) * (-c_ / length_);
}
double TravellingContraction::slope(double s, double t) const {
  return -a_ * depth_ * bump_derivative(s, t) / length_;
}

}  // namespace urosim::geometry
