#pragma once
/// The growth loop shared by the grid methods (Bennis et al. 1991, section 2.1 step I):
/// develop the initial curve, then curves to the left (i < index) one by one until the curve's
/// metric passes the left threshold or the next strip of quads is already taken, then the same to
/// the right. A method supplies how to develop the initial curve, how to develop curve i from its
/// developed neighbour(s), and its per-curve metric.
#include <functional>

#include "core/flatten/grid/grid_piece.h"

namespace unfurl {

struct GrowthSteps {
  /// Fills P (full grid, nu*nv x 2) on the initial curve C_i. over j in [j0, j1].
  std::function<void(int i, int j0, int j1, MatrixX2d& P)> initial;
  /// Fills P on curve C_i. from the developed curves beyond it: dir = -1 growing left (i+1, i+2.. are
  /// done), +1 growing right (i-1, i-2.. are done). i0 is the initial curve.
  std::function<void(int i, int dir, int i0, int j0, int j1, MatrixX2d& P)> next;
  /// The metric compared with the threshold for curve C_i. once developed.
  std::function<double(int i, int j0, int j1, const MatrixX2d& P)> metric;
};

/// Grows a piece of g around the u-family curve c within the free quads of mask. At least one strip
/// is always added when one is free (the smaller-metric side), so a piece always has quads; a note
/// records when that strip exceeds its threshold. Throws InvalidInput for a curve outside the grid
/// or an empty range, or for negative or NaN thresholds.
GridPiece grow_piece(const SampledGrid& g, const InitialCurve& c, const QuadMask& mask, const GrowOptions& opts,
                     const GrowthSteps& steps);

/// The curve's index range resolved against the grid (to = -1 means the last index).
InitialCurve resolve_curve(const SampledGrid& g, const InitialCurve& c);

}  // namespace unfurl
