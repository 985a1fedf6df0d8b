#pragma once
/// Isolines of a per-vertex field drawn on the surface (issue 14: curvature, the geodesic distance
/// from a curve) and the parallels of a mesh piece: the level sets, by the linear zero crossings on
/// the edges of core isolines (Lawonn 2014, section 2.5.5), as 3D segments that lie in the mesh's
/// triangles. No GL: the viewer uploads the segments to a LineBuffers.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/analysis/scalar_fields.h"
#include "core/curves/isoline_curves.h"  // isoline_levels and isoline_domain, shared with `unfurl curve isolines`
#include "core/flatten/charts/chart.h"
#include "core/flatten/mesh/mesh_graph.h"
#include "core/mesh/tri_mesh.h"
#include "render/line_buffers.h"

namespace unfurl::viewer {

/// The name of the isoline field that is not one of scalar_fields() (core's, shared with `unfurl curve
/// isolines`): here the geodesic distance from the selected piece's initial curve (curve_distance).
using unfurl::kDistanceField;

/// Level sets of a field: the segments (mm, each inside one triangle, its ends on the triangle's
/// edges) and the level each one belongs to.
struct FieldIsolines {
  std::vector<double> levels;              ///< the values drawn, ascending
  std::vector<render::Segment3> segments;  ///< every level's segments
  std::vector<int> level_of;               ///< per segment: its index into levels
};

/// The isolines phi = level for every entry of `levels` on the triangles of `mesh` whose three
/// corners have finite values and whose area is not zero (NaN curvature on a boundary and degenerate
/// faces leave gaps, not errors). phi has one value per vertex. Throws InvalidInput for phi of the
/// wrong size or a non-finite level.
FieldIsolines field_isolines(const TriMesh& mesh, const Eigen::VectorXd& phi, const std::vector<double>& levels);

/// `count` isolines of phi at isoline_levels over the robust range of its finite values (Tukey's
/// fences: a few outliers of a discrete curvature estimate do not squeeze every line into one place).
FieldIsolines field_isolines(const TriMesh& mesh, const Eigen::VectorXd& phi, int count);

/// The geodesic distance of every vertex of g's mesh from the vertex path `path`, along shortest
/// edge paths (Dijkstra, shortest_edge_path.h: the discrete distance the mesh growth uses), mm;
/// +infinity where no edge path reaches. Throws InvalidInput for a vertex outside the mesh.
Eigen::VectorXd curve_distance(const MeshGraph& g, const std::vector<int>& path);

/// The parallels of a piece grown around an initial curve (Bennis et al. 1991, section 2.1: the
/// curves C_i. beside the initial one; on a mesh the level sets of the distance from it,
/// docs/bennis_on_meshes.md): the isolines of `distance` (one value per source vertex, e.g.
/// curve_distance) on the chart's own triangles at spacing / 2, 3 spacing / 2, ... below the largest
/// distance in the piece: with the mean edge length as spacing, about one through the middle of each
/// ring the piece grew by (mesh_growth.h), the last one next to the outline where growth stopped. At
/// most 200 levels (the spacing widened). Throws InvalidInput for a spacing that is not positive and finite.
FieldIsolines piece_parallels(const Chart& chart, const Eigen::VectorXd& distance, double spacing);

}  // namespace unfurl::viewer
