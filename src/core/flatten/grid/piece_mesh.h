#pragma once
/// A grid piece as a triangle mesh with its flat points as UVs, so that the pieces of the grid
/// methods of Bennis, Vezien and Igelsias 1991 can be measured like any flattened mesh.
#include "core/flatten/grid/grid_piece.h"
#include "core/mesh/tri_mesh.h"
#include "core/surface/sampled_grid.h"

namespace unfurl {

/// The piece as a TriMesh: V = the grid points of rect (local rows), F = the two triangles per quad of
/// triangulate_grid ({M_i-1j-1, M_ij-1, M_i-1j}, {M_i-1j, M_ij-1, M_ij}) without triangles having two
/// coincident corners, UV = P, FUV = F. For summarize_distortion. Throws InvalidInput when the
/// piece's rect is outside g or P has the wrong size or is not finite.
TriMesh piece_mesh(const SampledGrid& g, const GridPiece& piece);

}  // namespace unfurl
