#include "solid/effects/contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "solid/effects/contact_kernels.hpp"
#include "solid/effects/registry.hpp"

namespace urosim::solid {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Barycentric slack of the foot point: closes the cracks at the convex edges of the other side,
// where a node's foot would otherwise fall just outside both faces of the edge.
constexpr double kInsideTolerance = 0.02;
// Below this many surface nodes the per-node loops run on one thread (barrier cost).
constexpr int kParallelNodes = 4000;
// penalty: auto costs the undamped wall a quarter of its step: the penetration falls only as
// 1 / (1 / (1 - cost)^2 - 1), and beyond about a third the contact would set the run's cost.
constexpr double kAutoStepCost = 0.25;
}  // namespace

Contact::Contact(const Node& node, const SolidModel& model) {
  const TetMesh& mesh = model.mesh();
  const std::string surface = node.text("surface", "lumen");
  faces_ = find_face_set(mesh, surface, node.path_of("surface"));
  UROSIM_CHECK(!faces_.empty(), node.path_of("surface"), ": face set '", surface, "' has no faces");

  // 1. Penalty (see the header: E_max is the modulus the wall's own step assumes).
  const WallMaterial& mat = model.material();
  // A table's last row can be far stiffer than the strains a run reaches (the Fung wall: G
  // rises 25x from eps 0.3 to 0.4); `modulus` names the stiffest Young's modulus in use instead.
  const std::optional<double> modulus =
      node.has("modulus") ? std::optional<double>(node.quantity("modulus", Dim::pressure))
                          : std::nullopt;
  UROSIM_CHECK(!modulus || *modulus > 0, node.path_of("modulus"), ": must be > 0 Ba");
  const double g_max = modulus ? *modulus / (2.0 * (1.0 + mat.poisson)) : mat.max_shear_modulus();
  const double e_max = 2.0 * (1.0 + mat.poisson) * g_max;
  const double h_min = model.min_altitude();
  const double k_ref = e_max / h_min;
  const std::optional<double> factor = node.quantity_or_word("penalty", Dim::none, "auto", {});
  UROSIM_CHECK(!factor || (*factor > 0 && std::isfinite(*factor)), node.path_of("penalty"), ": ",
               factor.value_or(0), " must be > 0 (a factor on E_max / h_min = ", k_ref,
               " Ba/cm) or auto");
  offset_ = node.quantity("offset", Dim::length, 0.0);
  UROSIM_CHECK(offset_ >= 0, node.path_of("offset"), ": ", offset_, " cm must be >= 0");
  const bool max_depth_given = node.has("max_depth");
  max_depth_ = node.quantity("max_depth", Dim::length, 0.0);
  UROSIM_CHECK(!max_depth_given || max_depth_ > 0, node.path_of("max_depth"), ": ", max_depth_,
               " cm must be > 0");
  damping_ = node.quantity("damping", Dim::none, 0.0);
  UROSIM_CHECK(damping_ >= 0 && damping_ < 1, node.path_of("damping"), ": ", damping_,
               " must lie in [0, 1): a fraction of the contact pair's critical damping");
  facing_ = node.quantity("facing", Dim::none, -0.3);
  UROSIM_CHECK(facing_ > -1 && facing_ < 1, node.path_of("facing"), ": ", facing_,
               " must lie in (-1, 1): the largest n_node . n_face of a contact pair");
  node.done();

  // 2. Local surface numbering and topology.
  for (const auto& t : faces_)
    nodes_.insert(nodes_.end(), t.begin(), t.end());
  std::sort(nodes_.begin(), nodes_.end());
  nodes_.erase(std::unique(nodes_.begin(), nodes_.end()), nodes_.end());
  const int n = static_cast<int>(nodes_.size());
  const std::size_t nf = faces_.size();
  std::vector<int> local(mesh.num_nodes(), -1);
  for (int i = 0; i < n; ++i)
    local[nodes_[i]] = i;
  local_faces_.resize(nf);
  for (std::size_t f = 0; f < nf; ++f)
    for (int j = 0; j < 3; ++j)
      local_faces_[f][j] = local[faces_[f][j]];
  node_face_start_.assign(n + 1, 0);
  for (const auto& t : local_faces_)
    for (int v : t)
      ++node_face_start_[v + 1];
  for (int i = 0; i < n; ++i)
    node_face_start_[i + 1] += node_face_start_[i];
  node_faces_.resize(node_face_start_[n]);
  {
    std::vector<int> cursor(node_face_start_.begin(), node_face_start_.end() - 1);
    for (std::size_t f = 0; f < nf; ++f)
      for (int v : local_faces_[f])
        node_faces_[cursor[v]++] = static_cast<int>(f);
  }
  // A node never pairs with a face touching itself or a surface neighbour.
  std::vector<int> ex_start(n + 1, 0), ex;
  for (int i = 0; i < n; ++i) {
    const std::size_t first = ex.size();
    for (int k = node_face_start_[i]; k < node_face_start_[i + 1]; ++k)
      for (int v : local_faces_[node_faces_[k]])
        ex.push_back(v);
    std::sort(ex.begin() + first, ex.end());
    ex.erase(std::unique(ex.begin() + first, ex.end()), ex.end());
    ex_start[i + 1] = static_cast<int>(ex.size());
  }

  // 3. Reference tributary areas; the thinnest element layer under the surface (each face's
  // tetrahedron's height over it): a wall is at least that thick.
  ref_node_area_.assign(n, 0.0);
  for (const auto& t : faces_) {
    const Vec3 a(&mesh.x[3 * t[0]]), b(&mesh.x[3 * t[1]]), c(&mesh.x[3 * t[2]]);
    const double area = 0.5 * (b - a).cross(c - a).norm();
    for (int v : t)
      ref_node_area_[local[v]] += area / 3.0;
  }
  double layer = kInf;
  for (const auto& tet : mesh.tets)
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> tri;
      for (int j = 0, k = 0; j < 4; ++j)
        if (j != skip) tri[k++] = local[tet[j]];
      if (tri[0] < 0 || tri[1] < 0 || tri[2] < 0) continue;
      std::array<int, 3> key = tri;
      std::sort(key.begin(), key.end());
      for (int k = node_face_start_[tri[0]]; k < node_face_start_[tri[0] + 1]; ++k) {
        std::array<int, 3> face = local_faces_[node_faces_[k]];
        std::sort(face.begin(), face.end());
        if (face != key) continue;
        const Vec3 a(&mesh.x[3 * tet[(skip + 1) % 4]]), b(&mesh.x[3 * tet[(skip + 2) % 4]]),
            c(&mesh.x[3 * tet[(skip + 3) % 4]]), apex(&mesh.x[3 * tet[skip]]);
        const Vec3 cr = (b - a).cross(c - a);
        layer = std::min(layer, std::abs(cr.dot(apex - a)) / cr.norm());
      }
    }
  if (!std::isfinite(layer)) layer = h_min;  // a face set that no tetrahedron owns
  // Half a layer never reaches past the wall; beyond two smallest altitudes the penalty has failed
  // anyway (with auto it takes a contact pressure of several E_max), and a deeper reach only
  // widens every search box.
  if (!max_depth_given) max_depth_ = std::min(0.5 * layer, 2.0 * h_min);

  // The contact spring of node i: omega^2 = 4 (k_n / 2) A_i / m_i (see stable_time_step).
  const auto mass = model.mass();
  auto max_area_per_mass = [&](std::span<const double> m) {
    double r = 0;
    for (int i = 0; i < n; ++i)
      r = std::max(r, ref_node_area_[i] / m[nodes_[i]]);
    return r;
  };
  const double area_per_mass = max_area_per_mass(mass);
  if (factor) {
    k_n_ = *factor * k_ref;
  } else {
    // auto: the stiffest spring that costs the undamped wall kAutoStepCost of its step,
    // omega_c^2 = omega_w^2 (1 / (1 - cost)^2 - 1) with omega_w = 2 c_p / h_min (the P wave).
    // Both at the material's density: the penalty is the mesh's and the wall's, and mass
    // scaling, which lifts the step of this spring with the wall's, leaves it as it is.
    const double lambda = 2.0 * g_max * mat.poisson / (1.0 - 2.0 * mat.poisson);
    const double omega_w = 2.0 * std::sqrt((lambda + 2.0 * g_max) / mat.density) / h_min;
    const double keep = 1.0 - kAutoStepCost;
    const double omega_c2 = omega_w * omega_w * (1.0 / (keep * keep) - 1.0);
    k_n_ = omega_c2 / (2.0 * max_area_per_mass(model.reference_mass()));
  }
  // Central differences with damping ratio xi at omega: omega dt <= 2 (sqrt(1 + xi^2) - xi).
  dt_contact_ = 2.0 / std::sqrt(2.0 * k_n_ * area_per_mass) *
                (std::sqrt(1.0 + damping_ * damping_) - damping_);
  // A fraction of the pair's critical damping 2 sqrt(k m_eff): k = (k_n / 2) A_i per pass and
  // m_eff = m_i / 2 (a node against a face of like nodes).
  if (damping_ > 0) {
    pair_damping_.resize(n);
    for (int i = 0; i < n; ++i)
      pair_damping_[i] =
          2.0 * damping_ * std::sqrt(0.5 * k_n_ * ref_node_area_[i] * 0.5 * mass[nodes_[i]]);
  }
  dt_wall_ = model.stable_time_step(0.0, g_max);
  // Every face a tested pair can involve lies within |d| < offset + max_depth of the node, its
  // foot point within 4 x tolerance x its longest edge of the triangle (clamping and renormalising
  // the barycentrics moves them by at most 4 x tolerance in all). Lists live until a node has
  // moved a quarter of the smallest altitude (or of max_depth) or a normal has turned by 0.1 (6
  // degrees): the skin widens every list, so it is kept small and rebuilds (O(n)) are cheap.
  ContactSearch::Options o;
  o.reach = offset_ + max_depth_;
  o.edge_slack = 4.0 * kInsideTolerance;
  o.skin = 0.5 * std::min(max_depth_, h_min);
  o.turn = 0.1;
  o.facing = facing_;
  search_.emplace(local_faces_, n, std::move(ex_start), std::move(ex), o);

  xs_.resize(3 * n);
  face_normal_.resize(3 * nf);
  frame_.resize(12 * nf);
  node_normal_.resize(3 * n);
  node_area_.resize(n);
  fc_.resize(3 * n);
  node_w_.resize(n);
  face_force_.assign(nf, 0.0);
  face_area_.assign(nf, 0.0);
  node_pressure_.assign(n, 0.0);
  node_gap_.assign(n, kInf);
  node_face_.assign(n, -1);
  min_gap_ = min_gap_run_ = kInf;
}

double Contact::stable_time_step() const {
  return 1.0 / std::sqrt(1.0 / (dt_wall_ * dt_wall_) + 1.0 / (dt_contact_ * dt_contact_));
}

void Contact::select_faces() {
  const int n = static_cast<int>(nodes_.size());
  const double lo = -max_depth_, hi = offset_ + max_depth_;
  // Each node writes its own slots only: the same result for any thread count.
#pragma omp parallel for schedule(static) if (n >= kParallelNodes)
  for (int i = 0; i < n; ++i) {
    const Vec3 x(&xs_[3 * i]);
    const double* ni = &node_normal_[3 * i];
    double best = kInf;
    int best_face = -1;
    std::array<double, 3> best_w{};
    for (int f : search_->candidates(i)) {
      const double* fr = &frame_[12 * f];
      if (ni[0] * fr[0] + ni[1] * fr[1] + ni[2] * fr[2] >= facing_) continue;
      const double d = frame_dot(fr, x);
      if (d <= lo || d >= hi || std::abs(d) >= std::abs(best)) continue;
      const double w1 = frame_dot(fr + 4, x);
      if (w1 < -kInsideTolerance) continue;
      const double w2 = frame_dot(fr + 8, x);
      if (w2 < -kInsideTolerance || 1.0 - w1 - w2 < -kInsideTolerance) continue;
      best = d;
      best_face = f;
      best_w = {1.0 - w1 - w2, w1, w2};
    }
    node_gap_[i] = best;
    node_face_[i] = best_face;
    node_w_[i] = best_w;
  }
}

void Contact::add_forces(const SolidState& state, double /*t*/, double /*load_factor*/,
                         std::span<double> f) {
  const int n = static_cast<int>(nodes_.size());
  const std::size_t nf = local_faces_.size();
  // 1. Current surface: positions, unit face normals and areas, area-weighted node normals. Every
  // loop writes its own slots: threads do not change a bit.
  const bool par = n >= kParallelNodes;
#pragma omp parallel if (par)
  {
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c)
        xs_[3 * i + c] = state.x[3 * nodes_[i] + c];
#pragma omp for schedule(static)
    for (std::size_t k = 0; k < nf; ++k) {
      const auto& t = local_faces_[k];
      const Vec3 a(&xs_[3 * t[0]]), b(&xs_[3 * t[1]]), c(&xs_[3 * t[2]]);
      const Vec3 cr = (b - a).cross(c - a);
      const double two_area = cr.norm();
      face_area_[k] = 0.5 * two_area;
      for (int c2 = 0; c2 < 3; ++c2)
        face_normal_[3 * k + c2] = cr[c2] / two_area;
    }
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) {
      Vec3 s = Vec3::Zero();
      double area = 0;
      for (int k = node_face_start_[i]; k < node_face_start_[i + 1]; ++k) {
        const int face = node_faces_[k];
        s += face_area_[face] * Vec3(&face_normal_[3 * face]);
        area += face_area_[face] / 3.0;
      }
      s.normalize();
      node_area_[i] = area;
      for (int c = 0; c < 3; ++c)
        node_normal_[3 * i + c] = s[c];
    }
  }

  // 2. Candidates (rebuilt only past the skin or the turn), the frames of the faces in their lists,
  // then each node's closest facing face.
  search_->update(xs_, face_normal_, node_normal_);
  const auto active = search_->active_faces();
  const int na = static_cast<int>(active.size());
#pragma omp parallel for schedule(static) if (par)
  for (int k = 0; k < na; ++k) {
    const int face = active[k];
    const auto& t = local_faces_[face];
    face_frame(Vec3(&xs_[3 * t[0]]), Vec3(&xs_[3 * t[1]]), Vec3(&xs_[3 * t[2]]),
               Vec3(&face_normal_[3 * face]), 2.0 * face_area_[face], &frame_[12 * face]);
  }
  select_faces();

  // 3. Penalty forces, gathered serially in node order (deterministic, no atomics; the pairs are
  // few). fc_ is still zero when the last step had no pair.
  if (had_pairs_) std::fill(fc_.begin(), fc_.end(), 0.0);
  const double k_pass = 0.5 * k_n_;
  min_gap_ = kInf;
  energy_ = 0;
  pair_force_ = 0;
  pairs_ = 0;
  std::array<Vec3, 4> pf;
  for (int i = 0; i < n; ++i) {
    min_gap_ = std::min(min_gap_, node_gap_[i]);
    const double depth = offset_ - node_gap_[i];
    if (node_face_[i] < 0 || depth <= 0) continue;
    const int face = node_face_[i];
    const auto& t = local_faces_[face];
    const Vec3 normal(&face_normal_[3 * face]);
    const auto weights = reaction_weights(node_w_[i]);
    double magnitude = k_pass * depth * ref_node_area_[i];
    if (damping_ > 0) {
      // Normal contact damping on the approach velocity (v at t - dt/2, as the wall's own
      // damping), never pulling the surfaces together: contact does not glue.
      Vec3 v_rel(&state.v[3 * nodes_[i]]);
      for (int j = 0; j < 3; ++j)
        v_rel -= weights[j] * Vec3(&state.v[3 * nodes_[t[j]]]);
      magnitude = std::max(0.0, magnitude - pair_damping_[i] * v_rel.dot(normal));
    }
    pair_forces(magnitude, normal, weights, pf);
    for (int c = 0; c < 3; ++c) {
      fc_[3 * i + c] += pf[0][c];
      for (int j = 0; j < 3; ++j)
        fc_[3 * t[j] + c] += pf[1 + j][c];
    }
    energy_ += 0.5 * k_pass * depth * depth * ref_node_area_[i];
    pair_force_ += k_pass * depth * ref_node_area_[i];
    ++pairs_;
  }
  min_gap_run_ = std::min(min_gap_run_, min_gap_);
  pairs_max_run_ = std::max(pairs_max_run_, pairs_);
  // No pair now or before: forces, pressures and face forces are all zero already.
  const bool skip = pairs_ == 0 && !had_pairs_;
  had_pairs_ = pairs_ > 0;
  total_force_ = 0;
  if (skip) return;

    // 4. Into the global force; per-node pressures and per-face forces for the diagnostics (the
    // sums in node order, after the parallel loops).
#pragma omp parallel if (par)
  {
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) {
      for (int c = 0; c < 3; ++c)
        f[3 * nodes_[i] + c] += fc_[3 * i + c];
      node_pressure_[i] = Vec3(&fc_[3 * i]).norm() / node_area_[i];
    }
    // A face gets a third of its area's share of each vertex's force: p_v A_face / 3.
#pragma omp for schedule(static)
    for (std::size_t k = 0; k < nf; ++k) {
      const auto& t = local_faces_[k];
      face_force_[k] = face_area_[k] / 3.0 *
                       (node_pressure_[t[0]] + node_pressure_[t[1]] + node_pressure_[t[2]]);
    }
  }
  double p_max = 0;
  for (int i = 0; i < n; ++i) {
    total_force_ += node_pressure_[i] * node_area_[i];
    p_max = std::max(p_max, node_pressure_[i]);
  }
  max_pressure_run_ = std::max(max_pressure_run_, p_max);
}

void Contact::results(std::map<std::string, double>& out) const {
  out["contact_max_pressure_Ba"] = max_pressure_run_;
  out["contact_min_signed_gap_cm"] = min_gap_run_;
  out["contact_pairs_max"] = pairs_max_run_;
  out["contact_penalty_Ba_per_cm"] = k_n_;
}

}  // namespace urosim::solid
