#include "core/flatten/grid/check_piece.h"

#include "core/error.h"

namespace unfurl::detail {

void check_piece(const SampledGrid& g, const GridPiece& piece) {
  const IndexRect& r = piece.rect;
  if (r.i0 < 0 || r.j0 < 0 || r.i1 >= g.nu || r.j1 >= g.nv || r.i1 < r.i0 || r.j1 < r.j0)
    throw InvalidInput(error_message("relax_piece", "piece rect outside the grid"));
  if (piece.P.rows() != static_cast<Eigen::Index>(r.ni()) * r.nj())
    throw InvalidInput(error_message("relax_piece", "piece P must have one row per point of its rect"));
  if (!piece.P.allFinite()) throw InvalidInput(error_message("relax_piece", "piece P is not finite"));
}

}  // namespace unfurl::detail
