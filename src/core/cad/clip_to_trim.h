#pragma once
/// The boundary triangles of a trimmed face's charts clipped to the trim curve in (u,v), so that a
/// piece's flat outline is the developed trim rather than the staircase of the grid quads inside it.
/// Each triangle with corners on both sides of the trim is cut where its edges cross the trim (found
/// with the trim's p-curves in (u,v), or by bisection on the face's trim test where they give none); a
/// cut point at parameter t along an edge is carried
/// by the same t to the triangle's flat image and its 3D facet: the triangle's affine map between its
/// (u,v), 3D and flat corners (Bennis et al. 1991, section 2.1: each triangle of the grid is developed
/// as a plane triangle), so each clipped part keeps its parent's distortion exactly.
#include <Eigen/Core>
#include <functional>
#include <map>
#include <utility>
#include <vector>

#include "core/flatten/charts/chart.h"
#include "core/mesh/tri_mesh.h"
#include "core/surface/parametric_surface.h"

namespace unfurl {

/// The face's trim test in (u,v): inside or on the boundary.
using TrimTest = std::function<bool(double, double)>;

/// The cut points made so far on the edges of one source (a face's flattening), shared by its charts
/// so that two charts cutting the same source edge get the same new source vertex.
struct TrimCuts {
  Eigen::Index first_row = 0;  ///< source rows of the cut points start here (the source's own row count)
  std::vector<Eigen::Vector3d> points;         ///< 3D cut points, source rows first_row + k
  std::map<std::pair<int, int>, int> by_edge;  ///< (inside source row, outside source row) -> k
};

/// What clipping did to one chart.
struct TrimClipCount {
  int clipped = 0;  ///< triangles cut by the trim (replaced by their parts inside)
  int dropped = 0;  ///< triangles with no corner inside (left out)
};

/// `chart` clipped to the trim: triangles with every corner inside kept, with none left out, the
/// others replaced by their parts inside (a triangle or a quadrilateral, split into two); vertices
/// of no kept triangle removed. `source_uv` (#source rows x 2) gives each source row's (u,v);
/// corners of one triangle are brought within half a period of its first corner on a periodic
/// `domain`. An edge from a corner inside to one outside is cut at its first crossing with the
/// polylines `trim_uv` (the trim's p-curves, (u,v)), else where bisection on `inside` puts the trim.
/// New vertices are appended to `cuts` (their source rows). Per-triangle curve_error is carried to
/// the parts. `count` (optional) receives the counts.
Chart clip_chart_to_trim(const Chart& chart, const MatrixX2d& source_uv, const ParamDomain& domain,
                         const TrimTest& inside, const std::vector<MatrixX2d>& trim_uv, TrimCuts& cuts,
                         TrimClipCount* count = nullptr);

}  // namespace unfurl
