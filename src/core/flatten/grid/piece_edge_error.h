#pragma once
/// The mean relative edge-length error of a grid piece, the second figure the relaxation of
/// Bennis, Vezien and Igelsias 1991 (section 4.2, relax.h) records for every iterate.
#include <vector>

#include "core/flatten/grid/grid_piece.h"
#include "core/mesh/tri_mesh.h"
#include "core/surface/sampled_grid.h"

namespace unfurl {

/// Mean relative edge-length error |d(P_a, P_b) - d(M_a, M_b)| / d(M_a, M_b) over the sides of the
/// triangles of piece_mesh, interior edges counted from both sides: the edge_length_error.mean of
/// summarize_distortion(piece_mesh(g, piece)) while no flat triangle degenerates. A one-row piece
/// (no triangles) uses its grid edges, zero-length ones left out. Throws InvalidInput when the
/// piece's rect is outside g or P has the wrong size or is not finite.
double piece_edge_error(const SampledGrid& g, const GridPiece& piece);

/// The triangle sides piece_edge_error measures, precomputed for many iterates: local rows a, b and
/// the 3D length of each side (interior edges twice).
struct PieceEdges {
  std::vector<int> a, b;
  std::vector<double> len;  ///< mm
  double mean_len = 0;      ///< mm
};
PieceEdges piece_edges(const SampledGrid& g, const IndexRect& rect);
/// piece_edge_error of flat points P (#points x 2) over precomputed sides.
double piece_edge_error(const PieceEdges& e, const MatrixX2d& P);

}  // namespace unfurl
