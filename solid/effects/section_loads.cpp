#include "solid/effects/section_loads.hpp"

#include <algorithm>

#include "common/error.hpp"

namespace urosim::solid {

double SectionRings::mean_spacing() const {
  return size() < 2 ? 0.0 : (arc.back() - arc.front()) / (size() - 1);
}

std::pair<int, int> SectionRings::between(double lo, double hi) const {
  if (lo > hi) return {0, 0};
  const auto first = std::lower_bound(arc.begin(), arc.end(), lo);
  const auto last = std::upper_bound(first, arc.end(), hi);
  return {static_cast<int>(first - arc.begin()), static_cast<int>(last - arc.begin())};
}

SectionRings section_rings(const TetMesh& mesh, const std::string& key, const std::string& what) {
  UROSIM_CHECK(!mesh.rings.empty(), key, ": the mesh has no cross-section rings; ", what,
               " needs a generated ureter or tube mesh");
  SectionRings s;
  s.start.push_back(0);
  for (std::size_t k = 0; k < mesh.rings.size(); ++k) {
    const MeshRing& ring = mesh.rings[k];
    UROSIM_CHECK(!ring.nodes.empty(), key, ": cross-section ring ", k + 1, " (arc length ",
                 ring.arc_length, " cm) has no nodes; the mesh's rings are broken");
    // The binary search of the loaded rings relies on the order.
    UROSIM_CHECK(k == 0 || ring.arc_length >= s.arc.back(), key, ": cross-section ring ", k + 1,
                 " (arc length ", ring.arc_length, " cm) comes after one at ", s.arc.back(),
                 " cm; the mesh's rings must be in order of arc length");
    const Vec3 t(ring.tangent[0], ring.tangent[1], ring.tangent[2]);
    UROSIM_CHECK(t.norm() > 0, key, ": cross-section ring ", k + 1,
                 " has a zero tangent; the mesh's rings are broken");
    s.arc.push_back(ring.arc_length);
    s.tangent.push_back(t.normalized());
    s.nodes.insert(s.nodes.end(), ring.nodes.begin(), ring.nodes.end());
    s.start.push_back(static_cast<int>(s.nodes.size()));
    s.centre0.push_back(section_centre(mesh.x, ring.nodes));
  }
  return s;
}

std::vector<double> tributary_areas(const TetMesh& mesh,
                                    std::span<const std::array<int, 3>> faces) {
  std::vector<double> area(mesh.num_nodes(), 0.0);
  for (const auto& tri : faces) {
    const Vec3 x0(&mesh.x[3 * tri[0]]), x1(&mesh.x[3 * tri[1]]), x2(&mesh.x[3 * tri[2]]);
    const double third = (x1 - x0).cross(x2 - x0).norm() / 6.0;
    for (int n : tri)
      area[n] += third;
  }
  return area;
}

}  // namespace urosim::solid
