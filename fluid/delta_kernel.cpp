#include "fluid/delta_kernel.hpp"

#include <cmath>
#include <numbers>

#include "common/error.hpp"

namespace urosim::fluid {

const std::vector<std::string>& delta_kernel_names() {
  static const std::vector<std::string> names{"roma_3", "peskin_4", "peskin_4_cosine"};
  return names;
}

DeltaKernel delta_kernel(const std::string& name) {
  const auto& names = delta_kernel_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<DeltaKernel>(i);
  std::string list;
  for (const auto& n : names)
    list += (list.empty() ? "" : ", ") + n;
  throw InputError(cat("ib kernel '", name, "' is not one of ", list));
}

double delta_phi(DeltaKernel kernel, double r) {
  const double a = std::abs(r);
  switch (kernel) {
    case DeltaKernel::kRoma3:
      if (a <= 0.5) return (1 + std::sqrt(1 - 3 * a * a)) / 3;
      if (a < 1.5) return (5 - 3 * a - std::sqrt(std::max(0.0, 1 - 3 * (1 - a) * (1 - a)))) / 6;
      return 0;
    case DeltaKernel::kPeskin4:
      if (a <= 1) return (3 - 2 * a + std::sqrt(1 + 4 * a - 4 * a * a)) / 8;
      if (a < 2) return (5 - 2 * a - std::sqrt(std::max(0.0, -7 + 12 * a - 4 * a * a))) / 8;
      return 0;
    case DeltaKernel::kPeskin4Cosine:
      return a < 2 ? (1 + std::cos(std::numbers::pi * a / 2)) / 4 : 0;
  }
  return 0;
}

double delta_half_width(DeltaKernel kernel) {
  return kernel == DeltaKernel::kRoma3 ? 1.5 : 2.0;
}

int delta_points(DeltaKernel kernel) {
  return kernel == DeltaKernel::kRoma3 ? 3 : 4;
}

}  // namespace urosim::fluid
