#pragma once
/// The development of section 4.1 of Bennis, Vezien and Igelsias 1991, the first half of their
/// relaxation technique (relax.h): a development that keeps the geodesic curvature in both
/// directions (Figure 10), each point the centroid of its candidates (centroid_stencil.h).
///
/// Grid methods work on u-family initial curves (grid_piece.h); transpose the grid for v curves.
#include "core/flatten/grid/grid_piece.h"
#include "core/flatten/grid/initial_curve.h"
#include "core/surface/sampled_grid.h"

namespace unfurl {

/// The section 4.1 development only, no relaxation: the initial curve C_i0. over j in [from, to] with
/// its geodesic curvature kept (develop_curve_geodesic), then curves C_i. to the left (i < i0) one by
/// one, then to the right, each scanned from its central point j_c = (j1 + j2) / 2 outwards to both
/// ends (j_c..j2, then j_c-1..j1); P_ij is the centroid of all candidates (centroid_stencil.h) whose
/// neighbour and reference are already processed: the piece so far, and the points of C_i. between
/// j_c and M_ij (each half sees only its own side, so a surface symmetric about C_.jc develops
/// symmetrically). If none exists, P_ij is the angle preserver's point from its neighbour on the
/// previous curve (the cross angle of section 3.4).
/// Growth on a side stops before the first curve whose metric C(C_i.) (section 4.1) exceeds that side's
/// threshold, or whose strip of quads is not free in mask:
///   C(C_i.) = 1 / (2I + J) * ( sum_{k=j1}^{j2-1} e(M_ik, M_ik+1)
///                            + sum_{k between i0 and i} (e(M_kj1, M_k+1j1) + e(M_kj2, M_k+1j2)) ),
///   e(A, B) = |d(A, B) - d(P_A, P_B)| / d(A, B), I = |i - i0|, J = j2 - j1;
/// zero-length chords (collapsed rows) are left out of the sums and of the count 2I + J. As in
/// grow_piece, when neither first strip passes, the one with the smaller metric is kept with a note.
/// curve_metric holds C(C_i.) per curve. Throws InvalidInput for a v-family curve, a curve outside the
/// grid, an empty range, or negative/NaN thresholds.
GridPiece develop_centroid(const SampledGrid& g, const InitialCurve& c, const QuadMask& mask, const GrowOptions& grow);

}  // namespace unfurl
