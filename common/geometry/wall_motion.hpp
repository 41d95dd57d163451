#pragma once
/// Laws of prescribed wall motion r(s, t): the wall's distance from its axis (a tube's radius, a
/// channel's half gap) at coordinate s along the axis and time t, with its rates. Shared by the
/// fluid's prescribed_wall and by the diagnostics that need to know where a contraction is
/// (reflux behind it), so the coupler and both executables place a contraction the same way.
#include <cmath>

namespace urosim::geometry {

class WallLaw {
 public:
  virtual ~WallLaw() = default;
  virtual double radius(double s, double t) const = 0;
  virtual double rate(double s, double t) const = 0;   ///< dr/dt (cm/s)
  virtual double slope(double s, double t) const = 0;  ///< dr/ds
  virtual double max_radius() const = 0;
  virtual double max_rate() const = 0;   ///< over all s and t
  virtual double max_slope() const = 0;  ///< over all s and t
  /// Where the law's feature is at time t (the crest, the contraction's centre), along s.
  virtual double position(double t) const = 0;
  /// A period of the motion (s) seen at a fixed s, or 0 when the motion does not repeat.
  virtual double period() const = 0;
};

/// The travelling sinusoid of Shapiro, Jaffrin & Weinberg: r = a [1 + phi sin(2 pi (s - c t) /
/// lambda)], phi in (0, 1).
class PeristalticWave final : public WallLaw {
 public:
  PeristalticWave(double mean_radius, double amplitude_ratio, double wavelength, double speed);
  double radius(double s, double t) const override;
  double rate(double s, double t) const override;
  double slope(double s, double t) const override;
  double max_radius() const override { return a_ * (1 + phi_); }
  double max_rate() const override;
  double max_slope() const override;
  double position(double t) const override { return c_ * t; }
  double period() const override { return lambda_ / std::abs(c_); }
  double mean_radius() const { return a_; }
  double amplitude_ratio() const { return phi_; }
  double wavelength() const { return lambda_; }
  double speed() const { return c_; }

 private:
  double a_, phi_, lambda_, c_;
};

/// One travelling contraction: r = a [1 - depth b(xi)], xi = (s - start - c t) / length, with the
/// smooth bump b = cos^2(pi xi) for |xi| < 1/2 and 0 beyond (the wall at rest ahead and behind).
class TravellingContraction final : public WallLaw {
 public:
  TravellingContraction(double rest_radius, double depth, double length, double speed,
                        double start);
  double radius(double s, double t) const override;
  double rate(double s, double t) const override;
  double slope(double s, double t) const override;
  double max_radius() const override { return a_; }
  double max_rate() const override { return a_ * depth_ * M_PI * c_ / length_; }
  double max_slope() const override { return a_ * depth_ * M_PI / length_; }
  double position(double t) const override { return start_ + c_ * t; }
  double period() const override { return 0; }

 private:
  double bump_derivative(double s, double t) const;  // db/dxi
  double a_, depth_, length_, c_, start_;
};

}  // namespace urosim::geometry
