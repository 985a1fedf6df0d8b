#pragma once
/// Scalar fields the viewer can show as heat maps, computed with the core's analysis/.
#include <Eigen/Core>

#include "core/mesh/tri_mesh.h"

namespace unfurl::viewer {

enum class HeatField {
  flat_area,     ///< log2 area ratio of the flattened UVs (0 = area preserved)
  catmull_area,  ///< log2 area ratio of the Catmull UVs, normalised by total area
  height,        ///< z coordinate, per vertex (mm)
};

/// Per-face log2((A_uv / sum A_uv) / (A_3d / sum A_3d)): 0 where a face keeps its share of the area.
/// Degenerate faces give NaN. `mesh` must have UVs.
Eigen::VectorXd log_area_ratio(const TriMesh& mesh);

}  // namespace unfurl::viewer
