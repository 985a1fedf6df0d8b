#pragma once
/// Lays flat pieces out side by side in one texture space, without overlap: shelf packing of their
/// bounding boxes (the step II layout of Bennis et al. 1991, section 2.1, for any method).
#include <Eigen/Geometry>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// One translation per box so that the moved boxes do not overlap: boxes sorted by height (stable),
/// placed left to right in rows of width max(widest box, 1.5 sqrt(total area)), with a margin of
/// max(1, 3 % of the largest box side) between them. An empty box gets a zero translation.
std::vector<Eigen::Vector2d> shelf_layout(const std::vector<Eigen::AlignedBox2d>& boxes);

/// Lays out pieces given per vertex: row v of `uv` belongs to piece vertex_piece[v] (0..num_pieces-1,
/// or -1: not moved); each piece's rows are moved by the shelf_layout offset of their bounding box.
void layout_vertex_pieces(const std::vector<int>& vertex_piece, int num_pieces, MatrixX2d& uv);

}  // namespace unfurl
