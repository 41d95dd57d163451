#include "fluid/ib_transfer.hpp"

#include <cmath>

#include "common/error.hpp"

namespace urosim::fluid {

int delta_ghosts(DeltaKernel) {
  // A point in a patch's cells reaches, past the box, the kernel's half-width less half a cell
  // in the cell-centred directions and the half-width in the face-normal one, rounded up to the
  // last grid point it touches: 2 layers for the 4-point kernels, and for the 3-point one too
  // (its last face, 1.5 cells on, lies two faces past a box that does not own its upper face).
  return 2;
}

Ownership ownership(const Grid& grid, const Decomposition& dec) {
  std::vector<OwnedBox> boxes;
  const auto& all = dec.all_patches();
  for (std::size_t p = 0; p < all.size(); ++p)
    boxes.push_back({all[p].lo, all[p].hi, dec.owner(p)});
  return Ownership(grid.lower, grid.spacing(), grid.cells, std::move(boxes));
}

IbTransfer::IbTransfer(const Grid& grid, const Decomposition& dec, DeltaKernel kernel)
    : grid_(grid),
      dec_(dec),
      kernel_(kernel),
      exchange_{GhostExchange(dec, Centring::kFaceX, delta_ghosts(kernel)),
                GhostExchange(dec, Centring::kFaceY, delta_ghosts(kernel)),
                GhostExchange(dec, Centring::kFaceZ, delta_ghosts(kernel))},
      ownership_(ownership(grid, dec)) {
  local_patch_.assign(dec.all_patches().size(), -1);
  for (std::size_t p = 0, n = 0; p < local_patch_.size(); ++p)
    if (dec.owner(p) == dec.rank()) local_patch_[p] = static_cast<int>(n++);
}

int IbTransfer::patch_of(const std::array<double, 3>& x) const {
  const int b = ownership_.box_of(x);
  return b < 0 ? -1 : local_patch_[b];
}

IbTransfer::Stencil IbTransfer::stencil(int c, const IbPoint& p) const {
  const std::array<double, 3>& x = p.x;
  Stencil s;
  s.patch = patch_of(x);
  if (s.patch < 0)
    throw std::logic_error(cat("IbTransfer: point (", x[0], ", ", x[1], ", ", x[2],
                               ") cm is not in this rank's cells"));
  const double half = delta_half_width(kernel_);
  const int points = delta_points(kernel_);
  for (int d = 0; d < 3; ++d) {
    const double offset = d == c ? 0.0 : 0.5;  // faces normal to c, cell centres across
    const double r = (x[d] - grid_.lower[d]) / grid_.h(d) - offset;
    int first = static_cast<int>(std::floor(r - half)) + 1;
    int last = first + points - 1;
    if (!grid_.periodic[d]) {
      // The last grid points of the domain: cells 0 .. N-1, or faces 0 .. N along c.
      first = std::max(first, 0);
      last = std::min(last, grid_.cells[d] - (d == c ? 0 : 1));
    }
    s.first[d] = first;
    s.count[d] = last - first + 1;
    double sum = 0;
    for (int a = 0; a < s.count[d]; ++a)
      sum += s.weight[d][a] = delta_phi(kernel_, first + a - r);
    for (int a = 0; a < s.count[d]; ++a)
      s.weight[d][a] /= sum;
  }
  const std::array<double, 3>& n = p.into_wall;
  if (n[0] != 0 || n[1] != 0 || n[2] != 0) {
    // The grid points on the wall's side of the point's tangent plane (on it counts).
    const auto at = [&](int d, int i) {
      return grid_.lower[d] + (i + (d == c ? 0.0 : 0.5)) * grid_.h(d) - x[d];
    };
    double kept = 0;
    for (int e = 0; e < s.count[2]; ++e)
      for (int b = 0; b < s.count[1]; ++b)
        for (int a = 0; a < s.count[0]; ++a) {
          const double side = at(0, s.first[0] + a) * n[0] + at(1, s.first[1] + b) * n[1] +
                              at(2, s.first[2] + e) * n[2];
          if (side < -1e-12 * grid_.h(c)) continue;
          s.half |= std::uint64_t{1} << (a + 4 * b + 16 * e);
          kept += s.weight[0][a] * s.weight[1][b] * s.weight[2][e];
        }
    // A kernel with nothing on the wall's side (a box face cuts it off) spreads in full.
    if (kept > 0)
      s.half_scale = 1 / kept;
    else
      s.half = 0;
  }
  if (dec_.reduced())
    for (int a = 0; a < s.count[0]; ++a)
      for (int b = 0; b < s.count[1]; ++b)
        for (int e = 0; e < s.count[2]; ++e) {
          std::array<int, 3> idx{s.first[0] + a, s.first[1] + b, s.first[2] + e};
          for (int d = 0; d < 3; ++d)
            if (grid_.periodic[d])
              idx[d] = (idx[d] % grid_.cells[d] + grid_.cells[d]) % grid_.cells[d];
          if (!dec_.face_exists(c, idx[0], idx[1], idx[2]))
            throw RunError(cat("immersed boundary: the kernel of the point at (", x[0], ", ", x[1],
                               ", ", x[2], ") cm reaches a removed block (", "xyz"[c], "-face ",
                               idx[0], ", ", idx[1], ", ", idx[2],
                               "); widen fluid.grid.blocks' margin"));
        }
  return s;
}

IbTransfer::Stencils IbTransfer::stencils(std::span<const IbPoint> points) const {
  Stencils s;
  s.reserve(3 * points.size());
  for (const IbPoint& p : points)
    for (int c = 0; c < 3; ++c)
      s.push_back(stencil(c, p));
  return s;
}

void IbTransfer::interpolate(const std::array<PatchField, 3>& u, std::span<const IbPoint> points,
                             std::span<std::array<double, 3>> out) const {
  interpolate(u, stencils(points), out);
}

void IbTransfer::interpolate(const std::array<PatchField, 3>& u, const Stencils& stencils,
                             std::span<std::array<double, 3>> out) const {
  for (std::size_t k = 0; k < out.size(); ++k)
    for (int c = 0; c < 3; ++c) {
      const Stencil& s = stencils[3 * k + c];
      const CellField& f = u[c][s.patch];
      double sum = 0;
      for (int e = 0; e < s.count[2]; ++e)
        for (int b = 0; b < s.count[1]; ++b) {
          const double wyz = s.weight[1][b] * s.weight[2][e];
          for (int a = 0; a < s.count[0]; ++a)
            sum += s.weight[0][a] * wyz * f(s.first[0] + a, s.first[1] + b, s.first[2] + e);
        }
      out[k][c] = sum;
    }
}

void IbTransfer::interpolate_gradient(const PatchField& p, std::span<const IbPoint> points,
                                      std::span<std::array<double, 3>> out) const {
  interpolate_gradient(p, stencils(points), out);
}

void IbTransfer::interpolate_gradient(const PatchField& p, const Stencils& stencils,
                                      std::span<std::array<double, 3>> out) const {
  for (std::size_t k = 0; k < out.size(); ++k)
    for (int c = 0; c < 3; ++c) {
      const Stencil& s = stencils[3 * k + c];
      const CellField& f = p[s.patch];
      std::array<int, 3> back{};
      back[c] = 1;
      double sum = 0;
      for (int e = 0; e < s.count[2]; ++e)
        for (int b = 0; b < s.count[1]; ++b) {
          const double wyz = s.weight[1][b] * s.weight[2][e];
          for (int a = 0; a < s.count[0]; ++a) {
            const int i = s.first[0] + a, j = s.first[1] + b, l = s.first[2] + e;
            sum += s.weight[0][a] * wyz * (f(i, j, l) - f(i - back[0], j - back[1], l - back[2]));
          }
        }
      out[k][c] = sum / grid_.h(c);
    }
}

void IbTransfer::spread(std::span<const IbPoint> points,
                        std::span<const std::array<double, 3>> values,
                        std::array<PatchField, 3>& f) const {
  spread(points, stencils(points), values, f);
}

void IbTransfer::spread(std::span<const IbPoint> points, const Stencils& stencils,
                        std::span<const std::array<double, 3>> values,
                        std::array<PatchField, 3>& f) const {
  const double inv_volume = 1.0 / grid_.cell_volume();
  for (std::size_t k = 0; k < points.size(); ++k)
    for (int c = 0; c < 3; ++c) {
      const Stencil& s = stencils[3 * k + c];
      CellField& g = f[c][s.patch];
      const double amount = values[k][c] * points[k].volume * inv_volume;
      if (s.half != 0) {
        for (int e = 0; e < s.count[2]; ++e)
          for (int b = 0; b < s.count[1]; ++b) {
            const double wyz = amount * s.half_scale * s.weight[1][b] * s.weight[2][e];
            for (int a = 0; a < s.count[0]; ++a)
              if (s.half >> (a + 4 * b + 16 * e) & 1)
                g(s.first[0] + a, s.first[1] + b, s.first[2] + e) += s.weight[0][a] * wyz;
          }
        continue;
      }
      for (int e = 0; e < s.count[2]; ++e)
        for (int b = 0; b < s.count[1]; ++b) {
          const double wyz = amount * s.weight[1][b] * s.weight[2][e];
          for (int a = 0; a < s.count[0]; ++a)
            g(s.first[0] + a, s.first[1] + b, s.first[2] + e) += s.weight[0][a] * wyz;
        }
    }
  for (int c = 0; c < 3; ++c)
    exchange_[c].accumulate(f[c]);
}

}  // namespace urosim::fluid
