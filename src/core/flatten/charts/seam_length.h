#pragma once
/// The length of the cuts a flattening makes: the 3D edges where the surface is opened (two pieces
/// meet, or one piece meets itself across split texture coordinates), as a pattern maker sews them
/// back. Each cut edge counts once, at its 3D length; the surface's own boundary is not a seam.
#include <vector>

#include "core/flatten/flattening.h"

namespace unfurl {

struct SeamLength {
  double total_mm = 0;               ///< every seam edge once
  std::vector<double> per_piece_mm;  ///< num_pieces: the seam edges on each piece's outline
};

/// Seams of assembled_mesh(f): edges with two or more triangles whose triangles lie in different pieces or
/// use different texture coordinates at its ends. O(#F) (edge_topology).
SeamLength seam_length(const Flattening& f);

}  // namespace unfurl
