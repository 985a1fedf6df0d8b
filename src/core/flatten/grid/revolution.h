#pragma once
/// The earlier revolution-surface flattening (Bennis et al. 1991, section 2.2, [3]): the
/// initial meridian C_i0. goes onto a straight line with its chord lengths kept, and each parallel
/// C_.j onto the straight line orthogonal to it through P_i0j, again with chord lengths kept.
/// On the hemisphere around its central meridian this is Sanson's sinusoidal projection.
/// Growth stops at the first curve whose Cr (eq. 1) passes the side's threshold.
#include "core/flatten/grid/grid_piece.h"

namespace unfurl {

/// One piece around the u-family curve c (see grid_piece.h), within the free quads of mask.
GridPiece develop_revolution(const SampledGrid& g, const InitialCurve& c, const QuadMask& mask,
                             const GrowOptions& opts = {});

}  // namespace unfurl
