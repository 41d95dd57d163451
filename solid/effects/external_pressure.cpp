#include "solid/effects/external_pressure.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "solid/effects/registry.hpp"

namespace urosim::solid {

ExternalPressure::ExternalPressure(const Node& node, const SolidModel& model) {
  const TetMesh& mesh = model.mesh();
  const auto sets = node.texts("sets");
  UROSIM_CHECK(!sets.empty(), node.path_of("sets"), ": name at least one face set");
  pressure_ = node.quantity("pressure", Dim::pressure);
  ramp_ = node.quantity("ramp", Dim::time, 0.0);
  UROSIM_CHECK(ramp_ >= 0, node.path_of("ramp"), ": must be >= 0 s");
  follower_ = node.choice("variant", {"follower", "radial_nodal_forces"}, "follower") == "follower";
  if (follower_) {
    for (const auto& s : sets) {
      const auto& faces = find_face_set(mesh, s, node.path_of("sets"));
      faces_.insert(faces_.end(), faces.begin(), faces.end());
    }
    node.done();
    return;
  }
  const auto p0 = node.has("axis_point") ? node.quantities("axis_point", Dim::length, 3)
                                         : std::vector<double>{0, 0, 0};
  const auto dir = node.has("axis_direction") ? node.quantities("axis_direction", Dim::none, 3)
                                              : std::vector<double>{0, 0, 1};
  const Vec3 a0(p0[0], p0[1], p0[2]);
  Vec3 axis(dir[0], dir[1], dir[2]);
  UROSIM_CHECK(axis.norm() > 0, node.path_of("axis_direction"), ": must be a non-zero vector");
  axis.normalize();
  double total_area = 0;
  for (const auto& s : sets) {
    const auto& n = find_node_set(mesh, s, node.path_of("sets"));
    nodes_.insert(nodes_.end(), n.begin(), n.end());
    if (mesh.face_sets.count(s))
      for (const auto& t : mesh.face_sets.at(s)) {
        const Vec3 x0(&mesh.x[3 * t[0]]), x1(&mesh.x[3 * t[1]]), x2(&mesh.x[3 * t[2]]);
        total_area += 0.5 * (x1 - x0).cross(x2 - x0).norm();
      }
  }
  std::sort(nodes_.begin(), nodes_.end());
  nodes_.erase(std::unique(nodes_.begin(), nodes_.end()), nodes_.end());
  UROSIM_CHECK(!nodes_.empty(), node.path_of("sets"), ": the sets hold no nodes");
  // The thesis fixed the area per node (0.008 cm^2, L.1190); by default share the set's area.
  const double area = node.has("area_per_node") ? node.quantity("area_per_node", Dim::area)
                                                : total_area / static_cast<double>(nodes_.size());
  UROSIM_CHECK(area > 0, node.path_of("area_per_node"),
               ": must be > 0 (or give face sets so the area can be shared out)");
  node.done();
  for (int n : nodes_) {
    Vec3 d = Vec3(&mesh.x[3 * n]) - a0;
    d -= d.dot(axis) * axis;  // Eqs 3.18-3.23: no axial component
    UROSIM_CHECK(d.norm() > 0, node.path(), ": node ", n + 1, " lies on the axis");
    const Vec3 fn = -pressure_ * area * d.normalized();
    node_force_.insert(node_force_.end(), {fn[0], fn[1], fn[2]});
  }
}

void ExternalPressure::add_forces(const SolidState& state, double t, double load_factor,
                                  std::span<double> f) {
  const double scale = load_factor * (ramp_ > 0 ? std::min(1.0, t / ramp_) : 1.0);
  if (follower_) {
    const double third = -pressure_ * scale / 6.0;  // area vector is half the cross product
    for (const auto& tri : faces_) {
      const Vec3 x0(&state.x[3 * tri[0]]), x1(&state.x[3 * tri[1]]), x2(&state.x[3 * tri[2]]);
      const Vec3 fn = third * (x1 - x0).cross(x2 - x0);
      for (int n : tri)
        for (int c = 0; c < 3; ++c)
          f[3 * n + c] += fn[c];
    }
    return;
  }
  for (std::size_t k = 0; k < nodes_.size(); ++k)
    for (int c = 0; c < 3; ++c)
      f[3 * nodes_[k] + c] += scale * node_force_[3 * k + c];
}

}  // namespace urosim::solid
