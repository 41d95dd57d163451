/// The mesh's files and figures of mesh_outputs.hpp.
#include "solid/mesh_outputs.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/field_writer.hpp"
#include "common/log.hpp"
#include "solid/mesh_ureter.hpp"

namespace urosim::solid {
namespace {

void report_ureter(const UreterMeshSpec& u, const TetMesh& mesh, Summary& summary) {
  const std::array<double, 2> seg = ureter_segment(u);
  const geometry::Bend bend = u.centerline.tightest_bend();
  summary.set("mesh", "resolution", u.resolution);
  summary.set("mesh", "around", u.around);
  summary.set("mesh", "layers", u.layers);
  summary.set("mesh", "element_size_cm", u.element_size);
  summary.set("mesh", "ring_spacing_cm",
              mesh.rings.size() > 1 ? (seg[1] - seg[0]) / (mesh.rings.size() - 1.0) : 0.0);
  summary.set("mesh", "centerline", u.centerline.source());
  summary.set("mesh", "centerline_length_cm", u.centerline.length());
  summary.set("mesh", "segment_start_cm", seg[0]);
  summary.set("mesh", "segment_end_cm", seg[1]);
  summary.set("mesh", "tightest_bend_radius_cm", bend.radius);
  summary.set("mesh", "tightest_bend_arc_length_cm", bend.arc_length);
  summary.set("mesh", "cross_section", u.section.describe());
  summary.set("mesh", "section_lumen_area_cm2", u.section.lumen_area());
  summary.set("mesh", "section_wall_area_cm2", u.section.wall_area());
  // Table 4.1 beside ours: the structured section is around x layers nodes.
  const UreterResolution& row = ureter_resolution(u.resolution);
  summary.set("resolution", "solid_rings", static_cast<long>(mesh.rings.size()));
  summary.set("resolution", "solid_nodes_per_section", u.around * u.layers);
  summary.set("resolution", "table_4_1_nodes_per_section", row.table_nodes_per_section);
  summary.set("resolution", "table_4_1_nodes", row.table_nodes);
  summary.set("resolution", "table_4_1_elements", row.table_elements);
  log_info("solid: ureter ", u.resolution, " section ", u.around, " x ", u.layers, " = ",
           u.around * u.layers, " nodes (Table 4.1: ", row.table_nodes_per_section, "), ",
           mesh.rings.size(), " rings over ", seg[1] - seg[0], " cm of ", u.centerline.source());
}

void write_ib_points(const std::filesystem::path& out_dir, double h, const TetMesh& mesh,
                     Summary& summary) {
  const geometry::IbPointSet p = lumen_ib_points(mesh, h);
  const geometry::IbPointStats& s = p.stats;
  std::vector<double> id(p.id.begin(), p.id.end());
  std::vector<double> parent(p.parent.begin(), p.parent.end());
  TetFieldWriter writer(out_dir, "ib_points", static_cast<std::size_t>(p.size()), {});
  writer.write(0.0, p.x, {{"area", 1, p.area}, {"id", 1, id}, {"parent_quad", 1, parent}}, {});

  const auto [along_lo, along_hi] =
      std::minmax_element(p.counts_along.begin(), p.counts_along.end());
  const auto [around_lo, around_hi] =
      std::minmax_element(p.counts_around.begin(), p.counts_around.end());
  const double lumen_area = face_set_area(mesh, mesh.face_sets.count("lumen") ? "lumen" : "inner");
  summary.set("resolution", "ib_points", s.points);
  summary.set("ib_points", "h_cm", s.h);
  summary.set("ib_points", "total_area_cm2", s.total_area);
  summary.set("ib_points", "lumen_area_cm2", lumen_area);
  summary.set("ib_points", "min_edge_cm", s.min_edge);
  summary.set("ib_points", "max_edge_cm", s.max_edge);
  summary.set("ib_points", "below_half_h", s.below_half_h);
  summary.set("ib_points", "above_h", s.above_h);
  summary.set("ib_points", "short_parent_edges", s.short_parent_edges);
  summary.set("ib_points", "per_ring_gap_min", static_cast<long>(*along_lo));
  summary.set("ib_points", "per_ring_gap_max", static_cast<long>(*along_hi));
  summary.set("ib_points", "per_column_min", static_cast<long>(*around_lo));
  summary.set("ib_points", "per_column_max", static_cast<long>(*around_hi));
  summary.set("ib_points", "describe", geometry::describe(s));
  summary.set("files", "ib_points", std::string("ib_points.xdmf"));
  log_info("solid: lumen ", geometry::describe(s));
}

}  // namespace

LumenGrid lumen_grid(const TetMesh& mesh) {
  LumenGrid g;
  g.rings = static_cast<int>(mesh.rings.size());
  UROSIM_CHECK(g.rings >= 2, "lumen grid: the mesh has ", g.rings,
               " section rings; accepted: 2 or more (generate: ureter, or ring_NNNN sets)");
  g.columns = static_cast<int>(mesh.rings[0].lumen.size());
  for (int r = 0; r < g.rings; ++r) {
    const auto& lumen = mesh.rings[r].lumen;
    UROSIM_CHECK(lumen.size() >= 3 && static_cast<int>(lumen.size()) == g.columns,
                 "lumen grid: ring ", r, " has ", lumen.size(), " lumen nodes and ring 0 has ",
                 g.columns, "; accepted: the same count, 3 or more, on every ring");
    for (int n : lumen) {
      g.node.push_back(n);
      for (int c = 0; c < 3; ++c)
        g.x.push_back(mesh.x[3 * static_cast<size_t>(n) + c]);
    }
  }
  return g;
}

geometry::IbPointSet lumen_ib_points(const TetMesh& mesh, double h,
                                     const geometry::IbOptions& options) {
  const LumenGrid g = lumen_grid(mesh);
  return geometry::subdivide_quad_grid(g.x, g.rings, g.columns, h, options);
}

double face_set_area(const TetMesh& mesh, const std::string& name) {
  const auto it = mesh.face_sets.find(name);
  if (it == mesh.face_sets.end()) return 0;
  double area = 0, carry = 0;  // Kahan: tens of thousands of small terms
  for (const auto& f : it->second) {
    const double* a = &mesh.x[3 * static_cast<size_t>(f[0])];
    const double* b = &mesh.x[3 * static_cast<size_t>(f[1])];
    const double* c = &mesh.x[3 * static_cast<size_t>(f[2])];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                         u[0] * v[1] - u[1] * v[0]};
    const double term = 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) - carry;
    const double sum = area + term;
    carry = (sum - area) - term;
    area = sum;
  }
  return area;
}

void write_mesh_outputs(const std::filesystem::path& out_dir, const SolidSetup& setup,
                        const TetMesh& mesh, Summary& summary) {
  summary.set("mesh", "kind", setup.mesh_kind);
  if (!mesh.rings.empty()) summary.set("mesh", "rings", static_cast<long>(mesh.rings.size()));
  if (setup.ureter) report_ureter(*setup.ureter, mesh, summary);
  if (setup.mesh_kind != "file") {
    try {
      write_gmsh(out_dir / "mesh.msh", mesh);
    } catch (const InputError& e) {  // an unwritable out dir is not the scene's fault
      throw RunError(e.what());
    }
    summary.set("files", "mesh", std::string("mesh.msh"));
  }
  if (setup.ib_points_h) write_ib_points(out_dir, *setup.ib_points_h, mesh, summary);
}

}  // namespace urosim::solid
