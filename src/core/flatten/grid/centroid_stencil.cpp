#include "core/flatten/grid/centroid_stencil.h"

#include <algorithm>
#include <cmath>

#include "core/flatten/grid/centroid_candidates.h"

namespace unfurl {

namespace {

// Unit direction of edge e = {a, b} (b = a + nj for even e, a + 1 for odd), or 0 when degenerate.
inline void edge_direction(const double* P, int e, int nj, double tol2, double* dir) {
  const int a = e >> 1, b = (e & 1) ? a + 1 : a + nj;
  const double ex = P[2 * b] - P[2 * a], ey = P[2 * b + 1] - P[2 * a + 1];
  const double l2 = ex * ex + ey * ey;
  if (l2 > tol2) {
    const double inv = 1.0 / std::sqrt(l2);
    dir[2 * e] = ex * inv;
    dir[2 * e + 1] = ey * inv;
  } else {
    dir[2 * e] = dir[2 * e + 1] = 0;
  }
}

// Centroid (relative to P_p) and dispersion of the candidates of point p; false when it has none.
// One pass, shifted by the first candidate so that the variance formula does not cancel:
// Dsp = mean |y|^2 - |mean y|^2 with y = c_k - c_0 of the size of the spread itself.
inline bool point_cluster(const CentroidStencil& s, const double* P, const double* dir, int p, double& cx, double& cy,
                          double& dsp) {
  const CentroidStencil::Candidate* cand = s.cand.data();
  const double px = P[2 * p], py = P[2 * p + 1];
  int m = 0;
  double x0 = 0, y0 = 0, sx = 0, sy = 0, sq = 0;
  for (int c = s.start[static_cast<size_t>(p)]; c < s.start[static_cast<size_t>(p) + 1]; ++c) {
    const CentroidStencil::Candidate& k = cand[c];
    const double ux = dir[2 * k.edge], uy = dir[2 * k.edge + 1];
    if (ux == 0 && uy == 0 && (k.x1 != 0 || k.x2 != 0)) continue;  // no reference direction
    const double dx = P[2 * k.kl] - px + k.x1 * ux - k.x2 * uy;
    const double dy = P[2 * k.kl + 1] - py + k.x1 * uy + k.x2 * ux;
    if (m == 0) {
      x0 = dx;
      y0 = dy;
    }
    const double ax = dx - x0, ay = dy - y0;
    sx += ax;
    sy += ay;
    sq += ax * ax + ay * ay;
    ++m;
  }
  if (m == 0) return false;
  const double inv = 1.0 / m, mx = sx * inv, my = sy * inv;
  cx = x0 + mx;
  cy = y0 + my;
  dsp = std::max(0.0, sq * inv - (mx * mx + my * my));
  return true;
}

void prepare_scratch(const CentroidStencil& s, CentroidScratch& scratch) {
  const size_t need = static_cast<size_t>(4) * static_cast<size_t>(s.ni) * static_cast<size_t>(s.nj);
  if (scratch.dir.size() < need) scratch.dir.assign(need, 0.0);
}

void all_directions(const CentroidStencil& s, const double* P, double* dir) {
  const double tol2 = s.tolerance * s.tolerance;
  for (int a = 0; a < s.ni; ++a)
    for (int b = 0; b < s.nj; ++b) {
      const int p = a * s.nj + b;
      if (a + 1 < s.ni) edge_direction(P, 2 * p, s.nj, tol2, dir);
      if (b + 1 < s.nj) edge_direction(P, 2 * p + 1, s.nj, tol2, dir);
    }
}

}  // namespace

CentroidStencil centroid_stencil(const SampledGrid& g, const IndexRect& rect) {
  CentroidStencil s;
  s.ni = rect.ni();
  s.nj = rect.nj();
  s.tolerance = coincidence_tolerance(g);
  const int n = s.ni * s.nj;
  s.start.assign(static_cast<size_t>(n) + 1, 0);
  s.cand.reserve(static_cast<size_t>(n) * 12);
  auto avail = [&](int i, int j) { return rect.contains(i, j); };
  for (int a = 0; a < s.ni; ++a)
    for (int b = 0; b < s.nj; ++b) {
      const int i = rect.i0 + a, j = rect.j0 + b;
      const Eigen::Vector3d Mij = g.point(i, j);
      detail::for_each_candidate(i, j, avail, [&](int ki, int kj, int ri, int rj) {
        CentroidStencil::Candidate c;
        if (!detail::frame_coords(g.point(ri, rj), g.point(ki, kj), Mij, g.normal(ki, kj), s.tolerance, c.x1, c.x2))
          return;
        c.kl = (ki - rect.i0) * s.nj + (kj - rect.j0);
        const int r = (ri - rect.i0) * s.nj + (rj - rect.j0);
        const int lo = std::min(c.kl, r);
        c.edge = 2 * lo + (ri == ki ? 1 : 0);
        if (r > c.kl) {  // d_edge runs from kl to r: the reference direction is -d_edge
          c.x1 = -c.x1;
          c.x2 = -c.x2;
        }
        s.cand.push_back(c);
      });
      s.start[static_cast<size_t>(a * s.nj + b) + 1] = static_cast<int>(s.cand.size());
    }
  return s;
}

double centroid_sweep(const CentroidStencil& s, const MatrixX2d& P, MatrixX2d& Q, CentroidScratch& scratch,
                      double omega) {
  const int n = s.ni * s.nj;
  if (n == 0) return 0;
  prepare_scratch(s, scratch);
  const double* Pd = P.data();
  double* Qd = Q.data();
  double* dir = scratch.dir.data();
  all_directions(s, Pd, dir);
  double total = 0;
  for (int p = 0; p < n; ++p) {
    double cx, cy, d;
    if (point_cluster(s, Pd, dir, p, cx, cy, d)) {
      total += d;
      Qd[2 * p] = Pd[2 * p] + omega * cx;
      Qd[2 * p + 1] = Pd[2 * p + 1] + omega * cy;
    } else {
      Qd[2 * p] = Pd[2 * p];
      Qd[2 * p + 1] = Pd[2 * p + 1];
    }
  }
  return total / n;
}

double centroid_sweep(const CentroidStencil& s, const MatrixX2d& P, MatrixX2d& Q, double omega) {
  CentroidScratch scratch;
  return centroid_sweep(s, P, Q, scratch, omega);
}

double centroid_sweep_in_place(const CentroidStencil& s, MatrixX2d& P, CentroidScratch& scratch) {
  const int n = s.ni * s.nj;
  if (n == 0) return 0;
  prepare_scratch(s, scratch);
  double* Pd = P.data();
  double* dir = scratch.dir.data();
  all_directions(s, Pd, dir);
  const double tol2 = s.tolerance * s.tolerance;
  double total = 0;
  for (int p = 0; p < n; ++p) {
    double cx, cy, d;
    if (!point_cluster(s, Pd, dir, p, cx, cy, d)) continue;
    total += d;
    Pd[2 * p] += cx;
    Pd[2 * p + 1] += cy;
    const int a = p / s.nj, b = p % s.nj;
    if (a + 1 < s.ni) edge_direction(Pd, 2 * p, s.nj, tol2, dir);
    if (b + 1 < s.nj) edge_direction(Pd, 2 * p + 1, s.nj, tol2, dir);
    if (a >= 1) edge_direction(Pd, 2 * (p - s.nj), s.nj, tol2, dir);
    if (b >= 1) edge_direction(Pd, 2 * (p - 1) + 1, s.nj, tol2, dir);
  }
  return total / n;
}

Eigen::VectorXd centroid_dispersion(const CentroidStencil& s, const MatrixX2d& P) {
  const int n = s.ni * s.nj;
  Eigen::VectorXd out = Eigen::VectorXd::Zero(n);
  if (n == 0) return out;
  CentroidScratch scratch;
  prepare_scratch(s, scratch);
  all_directions(s, P.data(), scratch.dir.data());
  for (int p = 0; p < n; ++p) {
    double cx, cy, d;
    if (point_cluster(s, P.data(), scratch.dir.data(), p, cx, cy, d)) out[p] = d;
  }
  return out;
}

}  // namespace unfurl
