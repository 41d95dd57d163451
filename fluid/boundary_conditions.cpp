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
    case Shape::kLumen:
      return lumen && lumen(a, b);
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

namespace {

// The ghost slab of width g beyond side `side` of direction d of a field's patch box b (cells,
// or faces of a tangential component), spanning the grown box in the other directions.
Box ghost_slab(const CellField& f, int d, int side) {
  Box slab = f.grown();
  const int g = f.ghosts();
  slab.lo[d] = side == 0 ? f.box().lo[d] - g : f.box().hi[d];
  slab.hi[d] = slab.lo[d] + g;
  return slab;
}

}  // namespace

void BoundaryConditions::set_fixed(std::array<PatchField, 3>& u, const Decomposition& dec) const {
  for (int d = 0; d < 3; ++d) {
    const auto t = tangential(d);
    for (CellField& field : u[d]) {
      const Box& b = field.box();
      for (int side = 0; side < 2; ++side) {
        // The patch's boundary face in d: its lower face, or the extra upper face its box holds.
        const int face = side == 0 ? b.lo[d] : b.hi[d] - 1;
        std::array<int, 3> probe = b.lo;
        probe[d] = side == 0 ? face - 1 : face;
        if (dec.active(probe[0], probe[1], probe[2])) continue;
        const bool grid_face =
            !grid_.periodic[d] && (side == 0 ? face == 0 : face == grid_.cells[d]);
        Box plane = b;
        plane.lo[d] = face;
        plane.hi[d] = face + 1;
        for_each_cell(plane, [&](int i, int j, int k) {
          if (!grid_face) {  // next to a removed block: free slip
            field(i, j, k) = 0.0;
            return;
          }
          const std::array<int, 3> idx{i, j, k};
          const BoundaryEntry& e = at(2 * d + side, idx[t[0]], idx[t[1]]);
          if (e.type != BcType::kPressure)
            field(i, j, k) = normal_velocity(2 * d + side, e, i, j, k);
        });
      }
    }
  }
}

void BoundaryConditions::fill_ghosts(std::array<PatchField, 3>& u, const Decomposition& dec) const {
  for (int d = 0; d < 3; ++d) {
    const auto t = tangential(d);
    for (int c = 0; c < 3; ++c)
      for (CellField& field : u[c]) {
        const Box& b = field.box();
        for (int side = 0; side < 2; ++side) {
          const Box slab = ghost_slab(field, d, side);
          if (c == d) {
            // Beyond the boundary face of the normal component: zero gradient (it feeds only
            // the momentum of a pressure face, whose value is an unknown).
            const int face = side == 0 ? b.lo[d] : b.hi[d] - 1;
            for_each_cell(slab, [&](int i, int j, int k) {
              if (dec.face_exists(d, i, j, k)) return;
              std::array<int, 3> m{i, j, k};
              m[d] = face;
              field(i, j, k) = field(m[0], m[1], m[2]);
            });
            continue;
          }
          for_each_cell(slab, [&](int i, int j, int k) {
            if (dec.face_exists(c, i, j, k)) return;  // a patch's: exchanged
            std::array<int, 3> m{i, j, k};
            m[d] = side == 0 ? 2 * b.lo[d] - 1 - m[d] : 2 * b.hi[d] - 1 - m[d];
            const double inside = field(m[0], m[1], m[2]);
            double& ghost = field(i, j, k);
            const bool grid_face =
                !grid_.periodic[d] && (side == 0 ? b.lo[d] == 0 : b.hi[d] == grid_.cells[d]);
            if (!grid_face) {  // a removed block: free slip
              ghost = inside;
              return;
            }
            const BoundaryEntry& e = at(2 * d + side, m[t[0]], m[t[1]]);
            ghost = e.type == BcType::kNoSlip || e.type == BcType::kVelocity
                        ? 2 * e.velocity[c] - inside
                        : inside;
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

void BoundaryConditions::fill_pressure_ghosts(PatchField& p, const Decomposition& dec,
                                              bool increment) const {
  for (int d = 0; d < 3; ++d) {
    const auto t = tangential(d);
    for (CellField& field : p) {
      const Box& b = field.box();
      for (int side = 0; side < 2; ++side) {
        const bool grid_face =
            !grid_.periodic[d] && (side == 0 ? b.lo[d] == 0 : b.hi[d] == grid_.cells[d]);
        for_each_cell(ghost_slab(field, d, side), [&](int i, int j, int k) {
          if (dec.active(i, j, k)) return;
          std::array<int, 3> m{i, j, k};
          m[d] = side == 0 ? 2 * b.lo[d] - 1 - m[d] : 2 * b.hi[d] - 1 - m[d];
          const double inside = field(m[0], m[1], m[2]);
          if (!grid_face) {  // a removed block: zero normal gradient
            field(i, j, k) = inside;
            return;
          }
          const BoundaryEntry& e = at(2 * d + side, m[t[0]], m[t[1]]);
          const double pb = increment ? 0.0 : e.pressure;
          field(i, j, k) = e.type == BcType::kPressure ? 2 * pb - inside : inside;
        });
      }
    }
  }
}

}  // namespace urosim::fluid
