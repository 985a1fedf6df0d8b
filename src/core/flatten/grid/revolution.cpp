#include "core/flatten/grid/revolution.h"

#include "core/flatten/grid/piece_growth.h"

namespace unfurl {

GridPiece develop_revolution(const SampledGrid& g, const InitialCurve& c, const QuadMask& mask,
                             const GrowOptions& opts) {
  GrowthSteps steps;
  steps.initial = [&](int i, int j0, int j1, MatrixX2d& P) {
    double s = 0;
    P.row(g.index(i, j0)) << 0, 0;
    for (int j = j0 + 1; j <= j1; ++j) {
      s += (g.M.row(g.index(i, j)) - g.M.row(g.index(i, j - 1))).norm();
      P.row(g.index(i, j)) << 0, s;
    }
  };
  steps.next = [&](int i, int dir, int, int j0, int j1, MatrixX2d& P) {
    const int prev = i - dir;
    for (int j = j0; j <= j1; ++j) {
      const double d = (g.M.row(g.index(i, j)) - g.M.row(g.index(prev, j))).norm();
      P(g.index(i, j), 0) = P(g.index(prev, j), 0) + dir * d;
      P(g.index(i, j), 1) = P(g.index(prev, j), 1);
    }
  };
  steps.metric = [&](int i, int j0, int j1, const MatrixX2d& P) { return curve_error_cr(g, P, i, j0, j1); };
  return grow_piece(g, c, mask, opts, steps);
}

}  // namespace unfurl
