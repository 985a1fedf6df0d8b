#pragma once
/// Geodesic-curvature-preserving flattening (Bennis et al. 1991, section 3): the initial
/// curve C_i0. is mapped with its geodesic curvature and chord lengths kept (the angle preserver
/// applied along it, section 3.3); each transversal curve C_.j starts by keeping the cross angle
/// with the initial curve (section 3.4) and continues with its own geodesic curvature kept.
/// Developable surfaces come out exact up to the chord approximation: a cone gives its disc sector.
/// Growth to the left and right stops when Cr (eq. 1) of the next curve passes that side's threshold.
#include "core/flatten/grid/grid_piece.h"

namespace unfurl {

/// Develops the curve C_i. over j in [j0, j1] into P (nu*nv x 2) with geodesic curvature and chord
/// lengths kept: P_i,j0 = (0, 0), the first chord along +y, then P_ij = P_(i,j-1)(M_ij).
void develop_curve_geodesic(const SampledGrid& g, int i, int j0, int j1, MatrixX2d& P);

/// One piece around the u-family curve c (see grid_piece.h), within the free quads of mask.
GridPiece develop_geodesic(const SampledGrid& g, const InitialCurve& c, const QuadMask& mask,
                           const GrowOptions& opts = {});

}  // namespace unfurl
