#pragma once
/// The input check shared by the section 4 functions of Bennis, Vezien and Igelsias 1991 that take
/// a GridPiece (dispersion.h, piece_edge_error.h, piece_mesh.h, relax.h). Internal to those files.
#include "core/flatten/grid/grid_piece.h"
#include "core/surface/sampled_grid.h"

namespace unfurl::detail {

/// Throws InvalidInput (reported as from relax_piece) unless piece.rect lies inside g and is not
/// empty, and piece.P has one finite row per point of the rect.
void check_piece(const SampledGrid& g, const GridPiece& piece);

}  // namespace unfurl::detail
