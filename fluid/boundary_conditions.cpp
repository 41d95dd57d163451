#include "fluid/boundary_conditions.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace urosim::fluid {

namespace {

const std::array<std::string, 6> kFaceNames{"x_lo", "x_hi", "y_lo", "y_hi", "z_lo", "z_hi"};

int clamp_index(int i, int n) {
  return std::clamp(i, 0, n - 1);
}

}  // namespace

bool Region::contains(double a, double b) const {
  switch (shape) {
    case Shape::kWhole:
      return true;
    case Shape::kDisc:
      return (a - centre[0]) * (a - centre[0]) + (b - centre[1]) * (b - centre[1]) <=
             radius * radius;
    case Shape::kPolygon: {
      // Even-odd ray crossing.
      bool inside = false;
      for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const auto& p = polygon[i];
        const auto& q = polygon[j];
        if ((p[1] > b) != (q[1] > b) && a < (q[0] - p[0]) * (b - p[1]) / (q[1] - p[1]) + p[0])
          inside = !inside;
      }
      return inside;
    }
  }
  return false;
}

BoundaryConditions::BoundaryConditions(const Grid& grid,
                                       std::array<std::vector<BoundaryEntry>, 6> faces)
    : grid_(grid), faces_(std::move(faces)) {
  for (int f = 0; f < 6; ++f) {
    const int d = f / 2;
    if (grid_.periodic[d]) continue;
    UROSIM_ASSERT(!faces_[f].empty());
    const auto [t0, t1] = tangential(d);
    const int na = grid_.cells[t0], nb = grid_.cells[t1];
    map_[f].assign(static_cast<std::size_t>(na) * nb, 0);
    for (int b = 0; b < nb; ++b)
      for (int a = 0; a < na; ++a) {
        const double xa = grid_.centre(t0, a), xb = grid_.centre(t1, b);
        std::size_t e = 0;
        while (e + 1 < faces_[f].size() && !faces_[f][e].region.contains(xa, xb))
          ++e;
        map_[f][static_cast<std::size_t>(b) * na + a] = static_cast<std::uint8_t>(e);
      }
  }
}

const BoundaryEntry& BoundaryConditions::at(int f, int a, int b) const {
  const auto [t0, t1] = tangential(f / 2);
  const int na = grid_.cells[t0];
  a = clamp_index(a, na);
  b = clamp_index(b, grid_.cells[t1]);
  return faces_[f][map_[f][static_cast<std::size_t>(b) * na + a]];
}

bool BoundaryConditions::has(int f, BcType type) const {
  return std::any_of(faces_[f].begin(), faces_[f].end(),
                     [&](const BoundaryEntry& e) { return e.type == type; });
}

bool BoundaryConditions::has(BcType type) const {
  for (int f = 0; f < 6; ++f)
    if (!grid_.periodic[f / 2] && has(f, type)) return true;
  return false;
}

double BoundaryConditions::normal_velocity(int f, const BoundaryEntry& e, int i, int j,
                                           int k) const {
  const int d = f / 2;
  if (e.type != BcType::kVelocity) return 0.0;
  double v = e.velocity[d];
  if (!e.parabolic) return v;
  const std::array<int, 3> idx{i, j, k};
  const auto t = tangential(d);
  const double a = grid_.centre(t[0], idx[t[0]]), b = grid_.centre(t[1], idx[t[1]]);
  if (e.region.shape == Region::Shape::kDisc) {
    const double r2 = (a - e.region.centre[0]) * (a - e.region.centre[0]) +
                      (b - e.region.centre[1]) * (b - e.region.centre[1]);
    return v * std::max(0.0, 1.0 - r2 / (e.region.radius * e.region.radius));
  }
  for (int n = 0; n < 2; ++n) {
    if (grid_.periodic[t[n]]) continue;
    const double s = (grid_.centre(t[n], idx[t[n]]) - grid_.lower[t[n]]) /
                     (grid_.upper[t[n]] - grid_.lower[t[n]]);
    v *= 4 * s * (1 - s);
  }
  return v;
}

void BoundaryConditions::set_fixed(std::array<CellField, 3>& u, const Decomposition& dec) const {
  for (int d = 0; d < 3; ++d) {
    if (grid_.periodic[d]) continue;
    const auto t = tangential(d);
    for (int side = 0; side < 2; ++side) {
      if (side == 0 ? !dec.at_lower(d) : !dec.at_upper(d)) continue;
      const int f = 2 * d + side;
      CellField& field = u[d];
      Box face = field.box();
      face.lo[d] = side == 0 ? 0 : grid_.cells[d];
      face.hi[d] = face.lo[d] + 1;
      for_each_cell(face, [&](int i, int j, int k) {
        const std::array<int, 3> idx{i, j, k};
        const BoundaryEntry& e = at(f, idx[t[0]], idx[t[1]]);
        if (e.type != BcType::kPressure) field(i, j, k) = normal_velocity(f, e, i, j, k);
      });
    }
  }
}

void BoundaryConditions::apply(std::array<CellField, 3>& u, const Decomposition& dec) const {
  set_fixed(u, dec);
  for (auto& c : u)
    exchange_ghosts(c, dec);
  for (int d = 0; d < 3; ++d) {
    if (grid_.periodic[d]) continue;
    const auto t = tangential(d);
    const int n = grid_.cells[d];
    for (int side = 0; side < 2; ++side) {
      if (side == 0 ? !dec.at_lower(d) : !dec.at_upper(d)) continue;
      const int f = 2 * d + side;
      for (int c = 0; c < 3; ++c) {
        CellField& field = u[c];
        const int g = field.ghosts();
        Box slab = field.grown();
        if (c == d) {
          // Beyond the face of the normal component: zero gradient (it only feeds the
          // momentum of a pressure face, whose value is an unknown).
          const int face = side == 0 ? 0 : n;
          slab.lo[d] = side == 0 ? -g : n + 1;
          slab.hi[d] = slab.lo[d] + g;
          for_each_cell(slab, [&](int i, int j, int k) {
            std::array<int, 3> m{i, j, k};
            m[d] = face;
            field(i, j, k) = field(m[0], m[1], m[2]);
          });
          continue;
        }
        slab.lo[d] = side == 0 ? -g : n;
        slab.hi[d] = slab.lo[d] + g;
        for_each_cell(slab, [&](int i, int j, int k) {
          std::array<int, 3> m{i, j, k};
          m[d] = side == 0 ? -1 - m[d] : 2 * n - 1 - m[d];
          const BoundaryEntry& e = at(f, m[t[0]], m[t[1]]);
          const double inside = field(m[0], m[1], m[2]);
          double& ghost = field(i, j, k);
          switch (e.type) {
            case BcType::kNoSlip:
            case BcType::kVelocity:
              ghost = 2 * e.velocity[c] - inside;
              break;
            default:
              ghost = inside;
          }
        });
      }
    }
  }
}

GhostRule BoundaryConditions::pressure_rule(int f, int i, int j, int k) const {
  const std::array<int, 3> idx{i, j, k};
  const auto t = tangential(f / 2);
  return at(f, idx[t[0]], idx[t[1]]).type == BcType::kPressure ? GhostRule::kDirichlet
                                                               : GhostRule::kNeumann;
}

void BoundaryConditions::apply_pressure(CellField& p, const Decomposition& dec,
                                        bool increment) const {
  exchange_ghosts(p, dec);
  for (int d = 0; d < 3; ++d) {
    if (grid_.periodic[d]) continue;
    const auto t = tangential(d);
    const int n = grid_.cells[d];
    for (int side = 0; side < 2; ++side) {
      if (side == 0 ? !dec.at_lower(d) : !dec.at_upper(d)) continue;
      const int f = 2 * d + side, g = p.ghosts();
      Box slab = p.grown();
      slab.lo[d] = side == 0 ? -g : n;
      slab.hi[d] = slab.lo[d] + g;
      for_each_cell(slab, [&](int i, int j, int k) {
        std::array<int, 3> m{i, j, k};
        m[d] = side == 0 ? -1 - m[d] : 2 * n - 1 - m[d];
        const BoundaryEntry& e = at(f, m[t[0]], m[t[1]]);
        const double inside = p(m[0], m[1], m[2]);
        const double pb = increment ? 0.0 : e.pressure;
        p(i, j, k) = e.type == BcType::kPressure ? 2 * pb - inside : inside;
      });
    }
  }
}

}  // namespace urosim::fluid
