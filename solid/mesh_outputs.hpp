#pragma once
/// What the mesh leaves in the out dir besides the fields: the generated mesh as Gmsh MSH 4.1 (to
/// open in Gmsh or ParaView, or to run again with mesh: {file: mesh.msh}), the lumen's
/// immersed-boundary points (thesis 4.3.1) as an XDMF point cloud, and their figures in the
/// summary.
#include <filesystem>
#include <string>
#include <vector>

#include "common/geometry/ib_points.hpp"
#include "common/summary.hpp"
#include "solid/mesh.hpp"
#include "solid/solid_setup.hpp"

namespace urosim::solid {

/// The structured lumen grid of a mesh's section rings: node (r, j) is rings[r].lumen[j].
struct LumenGrid {
  int rings = 0;          ///< cross-sections along the line
  int columns = 0;        ///< lumen nodes per ring (the grid is periodic around)
  std::vector<int> node;  ///< mesh node of (r, j) at r * columns + j
  std::vector<double> x;  ///< its reference position, 3 per grid node (cm)
};

/// The lumen grid of mesh.rings. @throws InputError when there are fewer than 2 rings, or rings
/// with fewer than 3 lumen nodes or different counts (named).
LumenGrid lumen_grid(const TetMesh& mesh);

/// The lumen's IB points: geometry::subdivide_quad_grid over lumen_grid(mesh), open along (the
/// lumen's ends are the fluid's inlet and outlet), periodic around; sub-triangle edges in
/// [h/2, h] where the grid allows (the stats say where not). The points' node indices are grid
/// indices r * columns + j, i.e. mesh node lumen_grid(mesh).node[i].
/// @param h  the fluid's smallest cell size (cm)
/// @throws InputError as lumen_grid and subdivide_quad_grid.
geometry::IbPointSet lumen_ib_points(const TetMesh& mesh, double h,
                                     const geometry::IbOptions& options = {});

/// Total area (cm^2) of the face set `name` (its flat triangles); 0 when there is no such set.
double face_set_area(const TetMesh& mesh, const std::string& name);

/// Writes, into `out_dir` (which must exist):
/// - mesh.msh, Gmsh MSH 4.1 with the face sets and the rings (write_gmsh), when the mesh was
///   generated (setup.mesh_kind tube or ureter), not read from a file;
/// - with setup.ib_points_h: ib_points.h5 + ib_points.xdmf, the lumen IB points as an XDMF
///   Polyvertex at their reference positions with point fields `area` (cm^2), `id` and
///   `parent_quad` (ParaView: open ib_points.xdmf, Apply, colour by area; Point Gaussian shows
///   them as dots).
/// Summary: files.mesh / files.ib_points; for a ureter mesh (setup.ureter) the section, line,
/// segment and resolution against Table 4.1 (mesh.*, resolution.solid_nodes_per_section,
/// resolution.table_4_1_nodes_per_section, ...); for IB points resolution.ib_points (the count),
/// ib_points.total_area_cm2, ib_points.lumen_area_cm2 (the lumen faces' area), the edge range
/// against [h/2, h] and ib_points.describe (geometry::describe).
/// @param mesh  the mesh in use (setup.mesh may have been moved into the model)
/// @throws InputError as lumen_ib_points; RunError when a file cannot be written.
void write_mesh_outputs(const std::filesystem::path& out_dir, const SolidSetup& setup,
                        const TetMesh& mesh, Summary& summary);

}  // namespace urosim::solid
