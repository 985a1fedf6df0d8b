#pragma once
/// The result every flattening method returns: a list of charts (charts/chart.h: each piece's own
/// triangles, flat coordinates, placement and figures) plus, built from them once by
/// assemble_flattening (charts/assemble_flattening.h), the whole textured mesh that analysis and
/// export read: the 3D mesh with the placed flat coordinates as per-corner texture coordinates and
/// the chart of each triangle. Flat coordinates are in millimetres for distance-preserving methods,
/// so a checkerboard of square size s is laid by uv / s; `uv_scale_is_physical` is false where they
/// are not.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/flatten/charts/chart.h"
#include "core/mesh/tri_mesh.h"

namespace unfurl {

struct Flattening {
  std::string method;
  std::vector<Chart> charts;  ///< the pieces, in the order the method made them
  bool uv_scale_is_physical = true;
  std::vector<std::string> notes;  ///< the method's remarks (each chart has its own: all_notes joins them)

  // Derived from `charts` by assemble_flattening; nothing else writes them.
  TriMesh mesh;           ///< V (3D, mm: the source's vertices), F, UV (placed), FUV; seams are split UVs
  Eigen::VectorXi piece;  ///< #F chart index of each triangle, 0..num_pieces-1
  /// #F, grid piece methods only (else empty): each chart's curve_error, in chart order.
  Eigen::VectorXd curve_error;
  int num_pieces = 0;     ///< charts.size()
  int iterations = 0;     ///< the most iterations of any chart
  bool converged = true;  ///< every chart met its stopping rule
};

}  // namespace unfurl
