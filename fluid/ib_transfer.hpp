#pragma once
/// Interpolation I and spreading D between the staggered velocity components and the immersed
/// boundary's points (thesis 2.4, Eqs 2.51-2.52): for component c at its grid points x (faces
/// normal to c, cell centres across),
///   I(u)_k = sum_x u(x) w_k(x),     D(F)(x) = sum_k F_k W_k w_k(x) / (dx dy dz),
/// w_k(x) = prod_d phi((x_d - X_k,d) / h_d) the kernel's weights (delta_kernel.hpp) and W_k the
/// point's volume: its area times the cube root of the cell volume (the shell of one cell's
/// thickness that the point stands for). With the same w in both, D is I's adjoint:
/// sum_k W_k F_k . I(u)_k = sum_x u . D(F) dx dy dz, and the spread force's total is the points'.
///
/// Near a non-periodic face of the box (the lumen meeting the inlet or the outlet) a kernel is
/// cut at the domain's last grid points (a face-normal component's boundary faces included) and
/// its weights along that direction are scaled to sum to one again, so both identities still
/// hold; across a periodic face it wraps through the ghosts. A kernel that would reach a removed
/// block of a reduced domain is an error naming the point.
///
/// Half distribution (Ji et al.'s HD forcing, thesis 2.4.2): a point that carries the unit
/// normal into its wall spreads only to the grid points on the wall's side of its tangent plane,
/// (x - X_k) . n_k >= 0, its weights there scaled to sum to one (the force's total is kept), so
/// the fluid side is not forced directly; interpolation stays full (the point's velocity is the
/// fluid's on both sides). D is then not I's adjoint: the forcing loop takes HD, the conjugate
/// gradient (which needs D = I^T) does not.
///
/// The fields need delta_ghosts(kernel) ghost layers; interpolate() wants them filled, spread()
/// adds into them and hands their share to the patches that own those cells.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "common/ownership.hpp"
#include "fluid/cell_field.hpp"
#include "fluid/decomposition.hpp"
#include "fluid/delta_kernel.hpp"
#include "fluid/ghost_exchange.hpp"
#include "fluid/grid.hpp"

namespace urosim::fluid {

struct IbPoint {
  std::array<double, 3> x{};  ///< cm
  double volume = 0;          ///< W: area x cube root of the cell volume (cm3)
  /// Half distribution: the unit normal into the wall (see above); zero: the full kernel.
  std::array<double, 3> into_wall{};
};

/// The ghost layers a kernel needs on every field it reads or spreads into.
int delta_ghosts(DeltaKernel kernel);

/// The decomposition's patches as the ownership map every side uses (common/ownership.hpp).
Ownership ownership(const Grid& grid, const Decomposition& dec);

class IbTransfer {
 public:
  /// One point's kernel for one component: where it starts, how far it reaches (truncated at
  /// the domain's faces) and its weights along each direction.
  struct Stencil {
    int patch = -1;
    std::array<int, 3> first{};                     // the first grid index along each direction
    std::array<int, 3> count{};                     // how many (<= 4)
    std::array<std::array<double, 4>, 3> weight{};  // along each direction, summing to 1
    /// Half distribution: the grid points spread to (bit a + 4 b + 16 e) and the factor that
    /// makes their weights sum to one; 0: all of them.
    std::uint64_t half = 0;
    double half_scale = 1;
  };
  /// Three per point (x, y, z components), for points that stay put over several transfers:
  /// the forcing loop's iterations reuse them (finding a kernel's cells and weights, and checking
  /// it against removed blocks, cost more than applying it).
  using Stencils = std::vector<Stencil>;

  IbTransfer(const Grid& grid, const Decomposition& dec, DeltaKernel kernel);

  /// The local patch whose cells hold x, or -1 (another rank's, outside the grid, or in a
  /// removed block): by ownership(), the coupler's rule.
  int patch_of(const std::array<double, 3>& x) const;
  /// The stencils of points held by this rank.
  /// @throws RunError when a kernel reaches a removed block, naming the point.
  Stencils stencils(std::span<const IbPoint> points) const;

  /// out[k] = I(u) at point k (each held by this rank). u's ghosts filled.
  void interpolate(const std::array<PatchField, 3>& u, std::span<const IbPoint> points,
                   std::span<std::array<double, 3>> out) const;
  void interpolate(const std::array<PatchField, 3>& u, const Stencils& stencils,
                   std::span<std::array<double, 3>> out) const;
  /// out[k] = I(grad p): each component of the face gradient (p(i) - p(i - e_c)) / h_c of the
  /// cell field p (ghosts filled), interpolated as that component is.
  void interpolate_gradient(const PatchField& p, std::span<const IbPoint> points,
                            std::span<std::array<double, 3>> out) const;
  void interpolate_gradient(const PatchField& p, const Stencils& stencils,
                            std::span<std::array<double, 3>> out) const;
  /// f += D(values); collective (the ghosts' share goes to its owners).
  void spread(std::span<const IbPoint> points, std::span<const std::array<double, 3>> values,
              std::array<PatchField, 3>& f) const;
  /// The same with the points' stencils (stencils(points)).
  void spread(std::span<const IbPoint> points, const Stencils& stencils,
              std::span<const std::array<double, 3>> values, std::array<PatchField, 3>& f) const;

  DeltaKernel kernel() const { return kernel_; }
  const Grid& grid() const { return grid_; }
  /// The rule that gives each position its rank (common/ownership.hpp).
  const Ownership& owners() const { return ownership_; }

 private:
  Stencil stencil(int c, const IbPoint& p) const;
  Grid grid_;
  const Decomposition& dec_;
  DeltaKernel kernel_;
  std::array<GhostExchange, 3> exchange_;
  Ownership ownership_;
  std::vector<int> local_patch_;  // by global patch: this rank's index of it, or -1
};

}  // namespace urosim::fluid
