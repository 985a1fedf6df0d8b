#include "core/flatten/grid/geodesic.h"

#include "core/flatten/grid/angle_preserver.h"
#include "core/flatten/grid/piece_growth.h"

namespace unfurl {

void develop_curve_geodesic(const SampledGrid& g, int i, int j0, int j1, MatrixX2d& P) {
  const double d01 = (g.M.row(g.index(i, j0 + 1)) - g.M.row(g.index(i, j0))).norm();
  P.row(g.index(i, j0)) << 0, 0;
  P.row(g.index(i, j0 + 1)) << 0, d01;
  for (int j = j0 + 2; j <= j1; ++j) {
    const int a = g.index(i, j - 2), b = g.index(i, j - 1), c = g.index(i, j);
    P.row(c) = angle_preserver(g.M.row(a), g.M.row(b), g.M.row(c), g.N.row(b), P.row(a), P.row(b)).transpose();
  }
}

GridPiece develop_geodesic(const SampledGrid& g, const InitialCurve& c, const QuadMask& mask, const GrowOptions& opts) {
  GrowthSteps steps;
  steps.initial = [&](int i, int j0, int j1, MatrixX2d& P) { develop_curve_geodesic(g, i, j0, j1, P); };
  steps.next = [&](int i, int dir, int i0, int j0, int j1, MatrixX2d& P) {
    const int prev = i - dir;
    for (int j = j0; j <= j1; ++j) {
      const int t = g.index(i, j), b = g.index(prev, j);
      if (prev == i0) {
        // Cross angle with the initial curve at M_i0j (section 3.4), against its neighbour j-1
        // (or j+1 at the start of the curve).
        const int a = g.index(i0, j > j0 ? j - 1 : j + 1);
        P.row(t) = angle_preserver(g.M.row(a), g.M.row(b), g.M.row(t), g.N.row(b), P.row(a), P.row(b)).transpose();
      } else {
        // Geodesic curvature of C_.j kept at M_prev,j.
        const int a = g.index(prev - dir, j);
        P.row(t) = angle_preserver(g.M.row(a), g.M.row(b), g.M.row(t), g.N.row(b), P.row(a), P.row(b)).transpose();
      }
    }
  };
  steps.metric = [&](int i, int j0, int j1, const MatrixX2d& P) { return curve_error_cr(g, P, i, j0, j1); };
  return grow_piece(g, c, mask, opts, steps);
}

}  // namespace unfurl
