#include "solid/effects/contact_search.hpp"

#include <algorithm>
#include <cmath>

namespace urosim::solid {

namespace {
double dist2(const double* a, const double* b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}
}  // namespace

ContactSearch::ContactSearch(std::vector<std::array<int, 3>> faces, int num_nodes,
                             std::vector<int> exclude_start, std::vector<int> exclude,
                             const Options& options)
    : faces_(std::move(faces)),
      n_(num_nodes),
      ex_start_(std::move(exclude_start)),
      ex_(std::move(exclude)),
      o_(options) {
  box_.resize(6 * faces_.size());
  face_cells_.resize(6 * faces_.size());
  cand_start_.assign(static_cast<std::size_t>(n_) + 1, 0);
}

bool ContactSearch::update(std::span<const double> x, std::span<const double> face_normal,
                           std::span<const double> node_normal) {
  bool stale = x_build_.size() != x.size();
  // A face point moves no more than its fastest vertex, so when no node has moved more than
  // skin/2, no node-face offset has changed by more than the skin since the build.
  const double move2 = 0.25 * o_.skin * o_.skin, turn2 = o_.turn * o_.turn;
  for (std::size_t i = 0; !stale && i < x.size(); i += 3)
    stale = dist2(&x[i], &x_build_[i]) > move2 || dist2(&node_normal[i], &nn_build_[i]) > turn2;
  for (std::size_t i = 0; !stale && i < face_normal.size(); i += 3)
    stale = dist2(&face_normal[i], &fn_build_[i]) > turn2;
  if (stale) rebuild(x, face_normal, node_normal);
  return stale;
}

bool ContactSearch::excluded(int i, const std::array<int, 3>& f) const {
  for (int k = ex_start_[i]; k < ex_start_[i + 1]; ++k)
    if (ex_[k] == f[0] || ex_[k] == f[1] || ex_[k] == f[2]) return true;
  return false;
}

void ContactSearch::rebuild(std::span<const double> x, std::span<const double> face_normal,
                            std::span<const double> node_normal) {
  ++rebuilds_;
  x_build_.assign(x.begin(), x.end());
  fn_build_.assign(face_normal.begin(), face_normal.end());
  nn_build_.assign(node_normal.begin(), node_normal.end());
  const std::size_t nf = faces_.size();
  if (n_ == 0 || nf == 0) {
    cand_.clear();
    active_.clear();
    std::fill(cand_start_.begin(), cand_start_.end(), 0);
    return;
  }

  // 1. Each face's box: a node pairing with it before the next build lies, at the build, within
  // skin (its own and the face's motion) + the foot point's slack (of an edge that may stretch by
  // the skin) + reach x (|n_c| + turn) of the face's box along axis c.
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (int i = 0; i < n_; ++i)
    for (int c = 0; c < 3; ++c) {
      lo[c] = std::min(lo[c], x[3 * i + c]);
      hi[c] = std::max(hi[c], x[3 * i + c]);
    }
  double grow_max = 0, grow_sum = 0;
  for (std::size_t f = 0; f < nf; ++f) {
    const double* p[3] = {&x[3 * faces_[f][0]], &x[3 * faces_[f][1]], &x[3 * faces_[f][2]]};
    const double edge =
        std::sqrt(std::max({dist2(p[0], p[1]), dist2(p[1], p[2]), dist2(p[2], p[0])}));
    const double lateral = o_.skin + o_.edge_slack * (edge + o_.skin);
    for (int c = 0; c < 3; ++c) {
      const double grow =
          lateral + o_.reach * std::min(1.0, std::abs(face_normal[3 * f + c]) + o_.turn);
      grow_max = std::max(grow_max, grow);
      grow_sum += grow;
      box_[6 * f + c] = std::min({p[0][c], p[1][c], p[2][c]}) - grow;
      box_[6 * f + 3 + c] = std::max({p[0][c], p[1][c], p[2][c]}) + grow;
    }
  }

  // 2. Cells: about as many as faces (a few faces per cell), at least twice the mean growth wide;
  // coarsened while the long faces of a swept mesh (0.7 cm along, 0.03 cm across) would fill too
  // many cells.
  double origin[3], span[3];
  for (int c = 0; c < 3; ++c) {
    origin[c] = lo[c] - grow_max;
    span[c] = hi[c] - lo[c] + 2 * grow_max;
  }
  const double volume = span[0] * span[1] * span[2];
  double cs = std::max(2 * grow_sum / (3.0 * static_cast<double>(nf)),
                       std::cbrt(volume / static_cast<double>(nf)));
  int dims[3];
  std::size_t entries = 0;
  for (int attempt = 0;; ++attempt) {
    for (int c = 0; c < 3; ++c)
      dims[c] = static_cast<int>(std::floor(span[c] / cs)) + 1;
    entries = 0;
    for (std::size_t f = 0; f < nf; ++f) {
      std::size_t count = 1;
      for (int c = 0; c < 3; ++c) {
        const int i0 =
            std::clamp(static_cast<int>((box_[6 * f + c] - origin[c]) / cs), 0, dims[c] - 1);
        const int i1 =
            std::clamp(static_cast<int>((box_[6 * f + 3 + c] - origin[c]) / cs), 0, dims[c] - 1);
        face_cells_[6 * f + c] = i0;
        face_cells_[6 * f + 3 + c] = i1;
        count *= static_cast<std::size_t>(i1 - i0 + 1);
      }
      entries += count;
    }
    const std::size_t cells = static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
    if ((entries <= 32 * nf + 64 && cells <= 4 * nf + 64) || attempt > 40) break;
    cs *= 1.5;
  }

  // 3. Counting sort of (cell, face) in face order: each cell's list is increasing.
  const std::size_t cells = static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
  cell_start_.assign(cells + 1, 0);
  auto for_each_cell = [&](std::size_t f, auto&& fn) {
    for (int k = face_cells_[6 * f + 2]; k <= face_cells_[6 * f + 5]; ++k)
      for (int j = face_cells_[6 * f + 1]; j <= face_cells_[6 * f + 4]; ++j)
        for (int i = face_cells_[6 * f]; i <= face_cells_[6 * f + 3]; ++i)
          fn((static_cast<std::size_t>(k) * dims[1] + j) * dims[0] + i);
  };
  for (std::size_t f = 0; f < nf; ++f)
    for_each_cell(f, [&](std::size_t cell) { ++cell_start_[cell + 1]; });
  for (std::size_t c = 0; c < cells; ++c)
    cell_start_[c + 1] += cell_start_[c];
  cell_faces_.resize(entries);
  cursor_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t f = 0; f < nf; ++f)
    for_each_cell(f, [&](std::size_t cell) { cell_faces_[cursor_[cell]++] = static_cast<int>(f); });

  // 4. Each node tests the faces of its own cell: in the grown box, not its own or a neighbour's,
  // and able to face it after both normals turn by `turn` (|a + u|.|b + v| <= a.b + 2 t + t^2).
  const double facing_limit = o_.facing + 2 * o_.turn + o_.turn * o_.turn;
  cand_.clear();
  cand_start_[0] = 0;
  for (int i = 0; i < n_; ++i) {
    const double* p = &x[3 * i];
    const double* ni = &node_normal[3 * i];
    int idx[3];
    for (int c = 0; c < 3; ++c)
      idx[c] = std::clamp(static_cast<int>((p[c] - origin[c]) / cs), 0, dims[c] - 1);
    const std::size_t cell =
        (static_cast<std::size_t>(idx[2]) * dims[1] + idx[1]) * dims[0] + idx[0];
    for (int k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
      const int f = cell_faces_[k];
      const double* b = &box_[6 * f];
      if (p[0] < b[0] || p[1] < b[1] || p[2] < b[2] || p[0] > b[3] || p[1] > b[4] || p[2] > b[5])
        continue;
      const double* nf = &face_normal[3 * f];
      if (ni[0] * nf[0] + ni[1] * nf[1] + ni[2] * nf[2] >= facing_limit) continue;
      if (excluded(i, faces_[f])) continue;
      cand_.push_back(f);
    }
    cand_start_[i + 1] = static_cast<int>(cand_.size());
  }
  is_active_.assign(nf, 0);
  for (int f : cand_)
    is_active_[f] = 1;
  active_.clear();
  for (std::size_t f = 0; f < nf; ++f)
    if (is_active_[f]) active_.push_back(static_cast<int>(f));
}

}  // namespace urosim::solid
