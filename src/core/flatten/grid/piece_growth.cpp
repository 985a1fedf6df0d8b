#include "core/flatten/grid/piece_growth.h"

#include <cmath>
#include <sstream>

#include "core/error.h"

namespace unfurl {

InitialCurve resolve_curve(const SampledGrid& g, const InitialCurve& c) {
  InitialCurve r = c;
  const bool u = c.family == InitialCurve::Family::U;
  const int n_index = u ? g.nu : g.nv, n_along = u ? g.nv : g.nu;
  if (r.to < 0) r.to = n_along - 1;
  std::ostringstream os;
  os << (u ? "u=" : "v=") << c.index << ":" << c.from << "-" << r.to;
  if (c.index < 0 || c.index >= n_index)
    throw InvalidInput(
        error_message("curve " + os.str(), "index outside the grid (0.." + std::to_string(n_index - 1) + ")"));
  if (r.from < 0 || r.to >= n_along || r.from >= r.to)
    throw InvalidInput(
        error_message("curve " + os.str(), "range must satisfy 0 <= from < to <= " + std::to_string(n_along - 1)));
  return r;
}

GridPiece grow_piece(const SampledGrid& g, const InitialCurve& curve, const QuadMask& mask, const GrowOptions& opts,
                     const GrowthSteps& steps) {
  if (curve.family != InitialCurve::Family::U)
    throw InvalidInput(error_message("grow_piece", "expects a u-family curve (transpose the grid for v curves)"));
  if (!(opts.threshold_left >= 0) || !(opts.threshold_right >= 0))
    throw InvalidInput(error_message("threshold", "must be a non-negative number"));
  const InitialCurve c = resolve_curve(g, curve);
  const int i0 = c.index, j0 = c.from, j1 = c.to;
  MatrixX2d P = MatrixX2d::Zero(g.M.rows(), 2);
  steps.initial(i0, j0, j1, P);

  GridPiece piece;
  piece.curve = c;
  std::vector<double> left, right;  // metrics of accepted curves, nearest first
  int lo = i0, hi = i0;
  bool left_open = true, right_open = true;
  auto try_side = [&](int dir, double threshold, std::vector<double>& metrics, bool force) {
    const int i = dir < 0 ? lo - 1 : hi + 1;
    const int strip = dir < 0 ? lo : hi + 1;
    if (i < 0 || i >= g.nu || !mask.strip_free(strip, j0, j1)) return false;
    steps.next(i, dir, i0, j0, j1, P);
    const double m = steps.metric(i, j0, j1, P);
    if (!std::isfinite(m) || (!force && m > threshold)) return false;
    metrics.push_back(m);
    (dir < 0 ? lo : hi) = i;
    return true;
  };
  while (left_open) left_open = try_side(-1, opts.threshold_left, left, false);
  while (right_open) right_open = try_side(+1, opts.threshold_right, right, false);
  if (lo == hi) {
    // Neither first strip passed its threshold: take the better one so the piece has quads.
    MatrixX2d keep = P;
    double ml = INFINITY, mr = INFINITY;
    if (i0 - 1 >= 0 && mask.strip_free(i0, j0, j1)) {
      steps.next(i0 - 1, -1, i0, j0, j1, P);
      ml = steps.metric(i0 - 1, j0, j1, P);
    }
    if (i0 + 1 < g.nu && mask.strip_free(i0 + 1, j0, j1)) {
      steps.next(i0 + 1, +1, i0, j0, j1, P);
      mr = steps.metric(i0 + 1, j0, j1, P);
    }
    P = keep;
    if (std::isfinite(ml) || std::isfinite(mr)) {
      const bool go_left = ml <= mr;
      try_side(go_left ? -1 : +1, 0, go_left ? left : right, true);
      std::ostringstream os;
      os << "minimum strip kept although its metric " << (go_left ? ml : mr) << " exceeds the threshold";
      piece.over_threshold = true;
      piece.notes.push_back(os.str());
    }
  }
  piece.rect = {lo, hi, j0, j1};
  piece.P.resize(static_cast<Eigen::Index>(piece.rect.ni()) * piece.rect.nj(), 2);
  for (int i = lo; i <= hi; ++i)
    for (int j = j0; j <= j1; ++j) piece.P.row(piece.local(i, j)) = P.row(g.index(i, j));
  piece.curve_metric.assign(static_cast<size_t>(piece.rect.ni()), 0.0);
  for (size_t k = 0; k < left.size(); ++k)
    piece.curve_metric[static_cast<size_t>(i0 - 1 - static_cast<int>(k) - lo)] = left[k];
  for (size_t k = 0; k < right.size(); ++k)
    piece.curve_metric[static_cast<size_t>(i0 + 1 + static_cast<int>(k) - lo)] = right[k];
  return piece;
}

}  // namespace unfurl
