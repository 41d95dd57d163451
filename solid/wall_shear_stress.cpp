#include "solid/wall_shear_stress.hpp"

#include <cmath>

#include "common/error.hpp"
#include "solid/coupled_march.hpp"

namespace urosim::solid {

WallShearStress::WallShearStress(const geometry::IbPointSet& points, std::vector<int> lumen_nodes,
                                 int columns, std::vector<double> ring_arc_length,
                                 std::vector<std::array<double, 3>> ring_tangent)
    : points_(points), lumen_nodes_(std::move(lumen_nodes)), columns_(columns) {
  UROSIM_CHECK(
      columns > 0 && ring_arc_length.size() >= 2 && ring_tangent.size() == ring_arc_length.size(),
      "wall shear stress: ", ring_arc_length.size(), " rings of ", columns, " columns, ",
      ring_tangent.size(), " tangents");
  for (std::size_t r = 0; r + 1 < ring_arc_length.size(); ++r) {
    gap_at_.push_back(0.5 * (ring_arc_length[r] + ring_arc_length[r + 1]));
    std::array<double, 3> t{};
    double len = 0;
    for (int d = 0; d < 3; ++d) {
      t[d] = ring_tangent[r][d] + ring_tangent[r + 1][d];
      len += t[d] * t[d];
    }
    for (int d = 0; d < 3; ++d)
      t[d] /= std::sqrt(len);
    gap_tangent_.push_back(t);
  }
  max_.assign(gap_at_.size(), 0.0);
  mean_ = max_;
  axial_ = max_;
}

void WallShearStress::open(const std::filesystem::path& out) {
  csv_.emplace(out / "wall_shear_stress.part.csv",
               std::vector<std::string>{"time_s", "arc_length_cm", "max_dyn_cm2", "mean_dyn_cm2",
                                        "axial_mean_dyn_cm2"});
}

void WallShearStress::sample(double t, const std::vector<double>& x,
                             const std::vector<double>& force) {
  std::vector<double> area(gap_at_.size(), 0.0), sum(gap_at_.size(), 0.0),
      along(gap_at_.size(), 0.0);
  std::fill(max_.begin(), max_.end(), 0.0);
  for (long p = 0; p < points_.size(); ++p) {
    const auto n = quad_normal(points_, lumen_nodes_, p, x);
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double* f = &force[3 * static_cast<std::size_t>(p)];
    const double fn = (f[0] * n[0] + f[1] * n[1] + f[2] * n[2]) / (len * len);
    const auto g = static_cast<std::size_t>(points_.parent[static_cast<std::size_t>(p)] / columns_);
    double t2 = 0;
    for (int d = 0; d < 3; ++d) {
      const double shear = f[d] - fn * n[d];
      t2 += shear * shear;
      along[g] += shear * gap_tangent_[g][d];
    }
    const double a = points_.area[static_cast<std::size_t>(p)];
    const double tau = std::sqrt(t2) / a;
    max_[g] = std::max(max_[g], tau);
    sum[g] += tau * a;
    area[g] += a;
  }
  for (std::size_t g = 0; g < gap_at_.size(); ++g) {
    mean_[g] = area[g] > 0 ? sum[g] / area[g] : 0.0;
    axial_[g] = area[g] > 0 ? along[g] / area[g] : 0.0;
    if (max_[g] > top_) {
      top_ = max_[g];
      top_at_ = gap_at_[g];
      top_time_ = t;
    }
    if (csv_) csv_->row({t, gap_at_[g], max_[g], mean_[g], axial_[g]});
  }
}

void WallShearStress::finish(const std::filesystem::path& out, Summary& summary) {
  summary.result("max_wall_shear_stress", top_);
  summary.result("max_wall_shear_stress_at_cm", top_at_);
  summary.result("max_wall_shear_stress_time_s", top_time_);
  // The middle half's mean: away from the ends, where the lumen meets the fluid's faces.
  const double lo = gap_at_.front() + 0.25 * (gap_at_.back() - gap_at_.front());
  const double hi = gap_at_.back() - 0.25 * (gap_at_.back() - gap_at_.front());
  double sum = 0, sum_axial = 0;
  int count = 0;
  for (std::size_t g = 0; g < gap_at_.size(); ++g)
    if (gap_at_[g] >= lo && gap_at_[g] <= hi) {
      sum += mean_[g];
      sum_axial += axial_[g];
      ++count;
    }
  summary.result("wall_shear_stress_middle", count > 0 ? sum / count : 0.0);
  summary.result("wall_shear_stress_middle_axial", count > 0 ? sum_axial / count : 0.0);
  if (csv_) {
    csv_.reset();
    std::filesystem::rename(out / "wall_shear_stress.part.csv", out / "wall_shear_stress.csv");
    summary.set("files", "wall_shear_stress", std::string("wall_shear_stress.csv"));
  }
}

}  // namespace urosim::solid
