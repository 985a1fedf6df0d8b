#pragma once
/// Where 3D points on a surface land in its flattening: each point goes to the nearest triangle of
/// the given charts and is carried by that triangle's affine map from 3D to the plane (barycentric
/// coordinates of its projection on the triangle's plane, not clamped, so points just beyond the
/// triangles, as a trim curve past the last quads inside it, are extrapolated).
#include <vector>

#include "core/flatten/charts/chart.h"
#include "core/mesh/tri_mesh.h"

namespace unfurl {

struct LocatedPolyline {
  MatrixX2d flat;       ///< #n x 2: each point in the layout (the chart's placement applied), mm
  double max_gap_mm = 0;  ///< the largest 3D distance from a point to its nearest triangle
  double flat_length_mm = 0;  ///< length of the flat polyline
  double length_mm = 0;       ///< length of the 3D polyline
  std::vector<int> chart;     ///< #n: the chart (index into the given list) each point was carried by
};

/// The points (#n x 3, mm, in order along a curve) on `charts`. Where two triangles are equally near
/// (the two sides of a periodic seam), the one whose image lies nearer the previous point's is kept,
/// so the flat polyline stays on one side. flat_length_mm sums each segment as carried by the chart of
/// its first point (a segment across two charts is not the gap between them in the layout).
/// Throws InvalidInput when the charts have no triangle.
LocatedPolyline locate_on_charts(const std::vector<const Chart*>& charts, const MatrixX3d& points);

}  // namespace unfurl
