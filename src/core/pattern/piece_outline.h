#pragma once
/// The outline of one pattern piece: the closed boundary loops of a chart's flat image, placed in the
/// layout (mm), each point carrying the surface vertex it comes from, so that the two sides of a seam
/// can be matched point by point (pattern_seams.h).
#include <vector>

#include "core/flatten/charts/chart.h"

namespace unfurl {

/// One closed boundary loop of a piece (the last point is not repeated).
struct OutlineLoop {
  MatrixX2d P;              ///< #P x 2 placed flat points (mm, layout frame)
  MatrixX3d X;              ///< #P x 3 the same points on the surface (mm)
  std::vector<int> source;  ///< #P source vertex (Chart::source_vertex) of each point
  /// Signed area (shoelace, mm^2): positive for the outer loop (counter-clockwise), negative for holes.
  double signed_area() const;
  /// Length of the closed polygon (mm).
  double perimeter() const;
};

/// The boundary loops of `c`'s flat image at its placement, from the sides of its triangles used by
/// one face only (in UV indices, so a cut inside the chart is on the outline too). Every loop runs with
/// the piece on its left: the outer loop (largest |area|, first) counter-clockwise, holes clockwise.
/// Empty for a chart without UVs. Throws InvalidInput when FUV leaves UV or F leaves the vertices.
std::vector<OutlineLoop> piece_outline(const Chart& c);

/// Flat area of `c`'s triangles at its placement (mm^2, the sum of their unsigned areas).
double chart_flat_area(const Chart& c);

}  // namespace unfurl
