#include "core/flatten/grid/develop_centroid.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/flatten/grid/angle_preserver.h"
#include "core/flatten/grid/centroid_candidates.h"
#include "core/flatten/grid/geodesic.h"
#include "core/flatten/grid/piece_growth.h"

namespace unfurl {

namespace {

// Section 4.1 metric C(C_i.).
double metric_c(const SampledGrid& g, const MatrixX2d& P, int i, int i0, int j1, int j2, double tol) {
  double sum = 0;
  int count = 0;
  auto chord = [&](int a, int b) {
    const double d3 = (g.M.row(a) - g.M.row(b)).norm();
    if (!(d3 > tol)) return;
    sum += std::abs(d3 - (P.row(a) - P.row(b)).norm()) / d3;
    ++count;
  };
  for (int k = j1; k < j2; ++k) chord(g.index(i, k), g.index(i, k + 1));
  for (int k = std::min(i, i0); k < std::max(i, i0); ++k) {
    chord(g.index(k, j1), g.index(k + 1, j1));
    chord(g.index(k, j2), g.index(k + 1, j2));
  }
  return count > 0 ? sum / count : 0.0;
}

}  // namespace

GridPiece develop_centroid(const SampledGrid& g, const InitialCurve& curve, const QuadMask& mask,
                           const GrowOptions& grow) {
  const double tol = coincidence_tolerance(g);
  // The processed curves are lo..hi (grow_piece grows the left side fully, then the right, so a
  // call for curve i on side dir tells where the processed range ends). The current curve C_cur. is
  // scanned from j_c to j2, then from j_c to j1; while M_cur,jcur is being processed, only the
  // points of the curve between j_c and jcur count as processed, so both halves are treated alike
  // (a symmetric surface gives a symmetric development).
  int i_init = 0, lo = 0, hi = -1, cur = -1, jcur = 0, j1 = 0, j2 = -1, jc = 0;
  std::vector<int> order;
  auto avail = [&](int i, int j) {
    if (j < j1 || j > j2 || i < 0 || i >= g.nu) return false;
    if (i >= lo && i <= hi) return true;
    return i == cur && (jcur >= jc ? (j >= jc && j < jcur) : (j <= jc && j > jcur));
  };
  GrowthSteps steps;
  steps.initial = [&](int i0, int from, int to, MatrixX2d& P) {
    i_init = lo = hi = i0;
    j1 = from;
    j2 = to;
    jc = (j1 + j2) / 2;
    order.clear();
    for (int j = jc; j <= j2; ++j) order.push_back(j);
    for (int j = jc - 1; j >= j1; --j) order.push_back(j);
    develop_curve_geodesic(g, i0, j1, j2, P);
  };
  steps.next = [&](int i, int dir, int, int, int, MatrixX2d& P) {
    (dir < 0 ? lo : hi) = i - dir;
    cur = i;
    for (int j : order) {
      jcur = j;
      const int t = g.index(i, j);
      const Eigen::Vector3d Mij = g.point(i, j);
      double sx = 0, sy = 0;
      int m = 0;
      detail::for_each_candidate(i, j, avail, [&](int ki, int kj, int ri, int rj) {
        double x1, x2;
        if (!detail::frame_coords(g.point(ri, rj), g.point(ki, kj), Mij, g.normal(ki, kj), tol, x1, x2)) return;
        const int kl = g.index(ki, kj), r = g.index(ri, rj);
        Eigen::Vector2d e = P.row(kl) - P.row(r);
        const double l = e.norm();
        if (!(l > tol) && !(x1 == 0 && x2 == 0)) return;
        Eigen::Vector2d q = P.row(kl).transpose();
        if (l > tol) {
          e /= l;
          q += x1 * e + x2 * Eigen::Vector2d(-e.y(), e.x());
        }
        sx += q.x();
        sy += q.y();
        ++m;
      });
      if (m > 0) {
        P.row(t) << sx / m, sy / m;
      } else {
        const int b = g.index(i - dir, j), a = g.index(i - dir, j > j1 ? j - 1 : j + 1);
        P.row(t) = angle_preserver(g.M.row(a), g.M.row(b), g.M.row(t), g.N.row(b), P.row(a), P.row(b)).transpose();
      }
    }
    cur = -1;
  };
  steps.metric = [&](int i, int, int, const MatrixX2d& P) { return metric_c(g, P, i, i_init, j1, j2, tol); };
  GridPiece piece = grow_piece(g, curve, mask, grow, steps);
  piece.iterations = 0;
  piece.converged = true;
  piece.metric = "C(C_i.)";
  return piece;
}

}  // namespace unfurl
