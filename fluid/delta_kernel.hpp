#pragma once
/// The regularised delta functions of the immersed boundary (thesis 2.4; Ji et al.'s direct
/// forcing), one-dimensional: the 3D kernel is the product over the directions,
///   delta_h(x) = prod_d phi((x_d - X_d) / h_d) / h_d.
/// Each phi vanishes beyond its half-width and sums to one over the grid points whatever the
/// shift (the partition of unity that makes the spread force's total the points' total):
/// - roma_3: Roma, Peskin & Berger 1999, 3 points (half-width 1.5); zero first moment, and
///   sum phi^2 = 1/2 for every shift.
/// - peskin_4: Peskin 2002's 4-point piecewise kernel (half-width 2); zero first moment, sum of
///   the even and of the odd points each 1/2 (no checkerboard coupling), sum phi^2 = 3/8.
/// - peskin_4_cosine: (1 + cos(pi r / 2)) / 4 (half-width 2); partition of unity and the even/odd
///   condition, but not the first moment (up to 0.021 h: a point's interpolated velocity sees
///   its kernel's centre off the point by that much).
#include <string>
#include <vector>

namespace urosim::fluid {

enum class DeltaKernel { kRoma3, kPeskin4, kPeskin4Cosine };

/// The scene's names: roma_3, peskin_4, peskin_4_cosine.
const std::vector<std::string>& delta_kernel_names();
/// @throws InputError naming the accepted names
DeltaKernel delta_kernel(const std::string& name);

/// phi(r), r in grid spacings.
double delta_phi(DeltaKernel kernel, double r);
/// The half-width of the support (cells): phi(r) = 0 for |r| >= half_width.
double delta_half_width(DeltaKernel kernel);
/// The grid points a kernel reaches along one direction: 3 or 4.
int delta_points(DeltaKernel kernel);

}  // namespace urosim::fluid
