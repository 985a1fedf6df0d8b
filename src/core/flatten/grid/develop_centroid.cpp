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

// Section 4.1 metric C(C_i.): the mean relative chord error over the boundary of the region between
// the initial curve C_i0. and C_i.: the chords of C_i. and those of the two transversals C_.j1, C_.j2
// from i0 to i. Growth adds one curve at a time on each side and never changes an accepted curve, so
// the transversal sums up to the previous curve are kept per side: each call costs the length of one
// curve, not the size of the piece.
class CurveMetricC {
 public:
  CurveMetricC(const SampledGrid& g, double tol) : g_(g), tol_(tol) {}
  void reset(int i0, int j1, int j2) {
    i0_ = i0;
    j1_ = j1;
    j2_ = j2;
    side_[0] = side_[1] = Sum{i0, 0, 0};
  }
  double operator()(const MatrixX2d& P, int i) {
    Sum cur;
    if (i != i0_) {
      const int dir = i < i0_ ? -1 : 1;
      Sum& s = side_[dir < 0 ? 0 : 1];
      // The kept sum must end at a curve between i0 and i - dir; otherwise start again from i0.
      if ((s.upto - (i - dir)) * dir > 0) s = Sum{i0_, 0, 0};
      for (; s.upto != i - dir; s.upto += dir) transversal(P, s.upto, s.upto + dir, s);
      cur = s;
      transversal(P, i - dir, i, cur);  // the newest strip, not kept: curve i may still be refused
    }
    for (int k = j1_; k < j2_; ++k) chord(P, g_.index(i, k), g_.index(i, k + 1), cur);
    return cur.count > 0 ? cur.sum / cur.count : 0.0;
  }

 private:
  struct Sum {
    int upto = 0;  // the transversal chords from i0 to `upto` are in sum
    double sum = 0;
    int count = 0;
  };
  void chord(const MatrixX2d& P, int a, int b, Sum& s) const {
    const double d3 = (g_.M.row(a) - g_.M.row(b)).norm();
    if (!(d3 > tol_)) return;
    s.sum += std::abs(d3 - (P.row(a) - P.row(b)).norm()) / d3;
    ++s.count;
  }
  void transversal(const MatrixX2d& P, int ia, int ib, Sum& s) const {
    chord(P, g_.index(ia, j1_), g_.index(ib, j1_), s);
    chord(P, g_.index(ia, j2_), g_.index(ib, j2_), s);
  }
  const SampledGrid& g_;
  double tol_;
  int i0_ = 0, j1_ = 0, j2_ = -1;
  Sum side_[2];
};

}  // namespace

GridPiece develop_centroid(const SampledGrid& g, const InitialCurve& curve, const QuadMask& mask,
                           const GrowOptions& grow) {
  const double tol = coincidence_tolerance(g);
  // The processed curves are lo..hi (grow_piece grows the left side fully, then the right, so a
  // call for curve i on side dir tells where the processed range ends). The current curve C_cur. is
  // scanned from j_c to j2, then from j_c to j1; while M_cur,jcur is being processed, only the
  // points of the curve between j_c and jcur count as processed, so both halves are treated alike
  // (a symmetric surface gives a symmetric development).
  int lo = 0, hi = -1, cur = -1, jcur = 0, j1 = 0, j2 = -1, jc = 0;
  std::vector<int> order;
  auto avail = [&](int i, int j) {
    if (j < j1 || j > j2 || i < 0 || i >= g.nu) return false;
    if (i >= lo && i <= hi) return true;
    return i == cur && (jcur >= jc ? (j >= jc && j < jcur) : (j <= jc && j > jcur));
  };
  CurveMetricC metric(g, tol);
  GrowthSteps steps;
  steps.initial = [&](int i0, int from, int to, MatrixX2d& P) {
    lo = hi = i0;
    metric.reset(i0, from, to);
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
  steps.metric = [&](int i, int, int, const MatrixX2d& P) { return metric(P, i); };
  GridPiece piece = grow_piece(g, curve, mask, grow, steps);
  piece.iterations = 0;
  piece.converged = true;
  piece.metric = "C(C_i.)";
  return piece;
}

}  // namespace unfurl
