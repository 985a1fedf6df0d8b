#pragma once
/// What a grown piece (a GridPiece on a grid, a MeshPiece on a mesh) tells its chart's figures about
/// how it was grown: the first seed's curve metric (Cr, eq. 1, or C(C_i.), section 4.1) per curve,
/// the relaxation's outcome, the threshold and the time.
#include "core/flatten/charts/chart.h"

namespace unfurl {

/// Copies the growth outcome of piece `p` (GridPiece or MeshPiece: automatic, metric, curve_metric,
/// iterations, converged, diverged, over_threshold, ms, notes) into `fig`; the rest of `fig` (method,
/// initial curve, grain, indices) is the caller's.
template <class Piece>
void copy_piece_outcome(const Piece& p, ChartFigures& fig) {
  fig.automatic = p.automatic;
  fig.metric = p.metric;
  fig.curve_metric = p.curve_metric;
  fig.iterations = p.iterations;
  fig.converged = p.converged;
  fig.diverged = p.diverged;
  fig.over_threshold = p.over_threshold;
  fig.ms = p.ms;
  fig.notes = p.notes;
}

}  // namespace unfurl
