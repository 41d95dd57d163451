#include "fluid/effects/wall.hpp"

#include <cmath>

#include "common/error.hpp"

namespace urosim::fluid {

Wall::Wall(std::string label, geometry::WallShape shape, double spacing, double retraction,
           std::unique_ptr<geometry::WallLaw> law, int along, std::array<double, 3> lumen_force)
    : label_(std::move(label)),
      shape_(shape),
      retraction_(retraction),
      law_(std::move(law)),
      along_(along),
      lumen_force_(lumen_force) {
  using K = geometry::WallShape::Kind;
  geometry::WallShape reference = shape_;
  double h = spacing;
  if (law_) {
    UROSIM_CHECK(shape_.kind == K::kTube || shape_.kind == K::kChannel, label_,
                 ": a moving wall is a tube or a channel");
    reference.radius = law_->max_radius();
    h = spacing / std::sqrt(1 + law_->max_slope() * law_->max_slope());
  }
  surface_ = geometry::make_wall(reference, h);
  surface_.points.stats.h = spacing;
}

void Wall::place(double t, WallState& out) const {
  const long n = size();
  out.x.resize(n);
  out.v.resize(n);
  out.normal.resize(n);
  out.area.resize(n);
  const bool round = shape_.kind == geometry::WallShape::Kind::kTube;
  const double r_ref = law_ ? law_->max_radius() : shape_.radius;
  for (long p = 0; p < n; ++p) {
    const double* x0 = &surface_.points.x[3 * p];
    const double* nrm = &surface_.normal[3 * p];
    double move = retraction_, rate = 0, stretch = 1;
    if (law_) {
      const double s = x0[along_], r = law_->radius(s, t), slope = law_->slope(s, t);
      move += r - r_ref;
      rate = law_->rate(s, t);
      stretch = std::sqrt(1 + slope * slope) * (round ? r / r_ref : 1.0);
    }
    for (int d = 0; d < 3; ++d) {
      out.x[p][d] = x0[d] + move * nrm[d];
      out.v[p][d] = rate * nrm[d];
      out.normal[p][d] = nrm[d];
    }
    out.area[p] = surface_.points.area[p] * stretch;
  }
}

bool Wall::in_lumen(const std::array<double, 3>& x, double t, double grow) const {
  if (!law_) return geometry::in_lumen(shape_, x, grow);
  geometry::WallShape now = shape_;
  now.radius = law_->radius(x[along_], t);
  return geometry::in_lumen(now, x, grow);
}

double Wall::max_speed() const {
  return law_ ? law_->max_rate() : 0.0;
}

}  // namespace urosim::fluid
