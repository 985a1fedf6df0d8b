#include "core/flatten/grid/relax.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "core/flatten/energy/relax_energy.h"
#include "core/flatten/grid/angle_preserver.h"
#include "core/flatten/grid/geodesic.h"
#include "core/flatten/grid/piece_growth.h"

namespace unfurl {

namespace {

// Coordinates of M_ij in the angle-preserver frame at M_kl with reference M_r (angle_preserver.h,
// steps 1-3), or false when the reference direction is degenerate. A chord M_kl M_ij of zero length
// gives x = 0 whatever the reference.
bool frame_coords(const Eigen::Vector3d& Mr, const Eigen::Vector3d& Mkl, const Eigen::Vector3d& Mij,
                  const Eigen::Vector3d& n, double tol, double& x1, double& x2) {
  const double chord = (Mij - Mkl).norm();
  if (!(chord > tol)) {
    x1 = x2 = 0;
    return true;
  }
  const Eigen::Vector3d M1t = Mr + ((Mkl - Mr).dot(n)) * n;
  const Eigen::Vector3d M3t = Mij + ((Mkl - Mij).dot(n)) * n;
  Eigen::Vector3d e1p = Mkl - M1t;
  const double l1 = e1p.norm();
  const Eigen::Vector3d d3 = M3t - Mkl;
  const double l3 = d3.norm();
  if (!(l1 > tol) || !(l3 > tol)) return false;
  e1p /= l1;
  const Eigen::Vector3d e2p = n.cross(e1p);
  const Eigen::Vector3d M3p = (chord / l3) * d3;
  x1 = M3p.dot(e1p);
  x2 = M3p.dot(e2p);
  return std::isfinite(x1) && std::isfinite(x2);
}

// Calls f(kl_i, kl_j, r_i, r_j) for every (neighbour, reference) pair of M_ij (Figure 10 / 11) for
// which avail() holds on both, in the fixed order: neighbours i-1j, ij+1, i+1j, ij-1; for each the
// reference beyond it (theta3) then the two across (theta1, theta2).
template <class Avail, class F>
void for_each_candidate(int i, int j, const Avail& avail, const F& f) {
  static constexpr int di[4] = {-1, 0, 1, 0}, dj[4] = {0, 1, 0, -1};
  for (int s = 0; s < 4; ++s) {
    const int ki = i + di[s], kj = j + dj[s];
    if (!avail(ki, kj)) continue;
    const int refs[3][2] = {{ki + di[s], kj + dj[s]}, {ki + dj[s], kj + di[s]}, {ki - dj[s], kj - di[s]}};
    for (const auto& r : refs)
      if (avail(r[0], r[1])) f(ki, kj, r[0], r[1]);
  }
}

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

void check_piece(const SampledGrid& g, const GridPiece& piece) {
  const IndexRect& r = piece.rect;
  if (r.i0 < 0 || r.j0 < 0 || r.i1 >= g.nu || r.j1 >= g.nv || r.i1 < r.i0 || r.j1 < r.j0)
    throw InvalidInput(error_message("relax_piece", "piece rect outside the grid"));
  if (piece.P.rows() != static_cast<Eigen::Index>(r.ni()) * r.nj())
    throw InvalidInput(error_message("relax_piece", "piece P must have one row per point of its rect"));
  if (!piece.P.allFinite()) throw InvalidInput(error_message("relax_piece", "piece P is not finite"));
}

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

PieceEdges piece_edges(const SampledGrid& g, const IndexRect& rect) {
  PieceEdges e;
  const double tol = coincidence_tolerance(g);
  const int ni = rect.ni(), nj = rect.nj();
  auto M = [&](int p) { return g.M.row(g.index(rect.i0 + p / nj, rect.j0 + p % nj)); };
  auto same = [&](int x, int y) { return (M(x) - M(y)).norm() <= tol; };
  auto tri = [&](int x, int y, int z) {
    if (same(x, y) || same(y, z) || same(x, z)) return;
    const int v[3] = {x, y, z};
    for (int k = 0; k < 3; ++k) {
      e.a.push_back(v[k]);
      e.b.push_back(v[(k + 1) % 3]);
      e.len.push_back((M(v[k]) - M(v[(k + 1) % 3])).norm());
    }
  };
  for (int a = 1; a < ni; ++a)
    for (int b = 1; b < nj; ++b) {
      const int p = (a - 1) * nj + (b - 1), q = a * nj + (b - 1), c = (a - 1) * nj + b, d = a * nj + b;
      tri(p, q, c);
      tri(c, q, d);
    }
  if (ni == 1 || nj == 1)  // no triangles: the grid edges of the single row or column
    for (int p = 0; p + 1 < ni * nj; ++p)
      if (!same(p, p + 1)) {
        e.a.push_back(p);
        e.b.push_back(p + 1);
        e.len.push_back((M(p) - M(p + 1)).norm());
      }
  double s = 0;
  for (double l : e.len) s += l;
  e.mean_len = e.len.empty() ? 0 : s / static_cast<double>(e.len.size());
  return e;
}

double piece_edge_error(const PieceEdges& e, const MatrixX2d& P) {
  if (e.len.empty()) return 0;
  double s = 0;
  for (size_t k = 0; k < e.len.size(); ++k) s += std::abs((P.row(e.a[k]) - P.row(e.b[k])).norm() - e.len[k]) / e.len[k];
  return s / static_cast<double>(e.len.size());
}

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
      for_each_candidate(i, j, avail, [&](int ki, int kj, int ri, int rj) {
        CentroidStencil::Candidate c;
        if (!frame_coords(g.point(ri, rj), g.point(ki, kj), Mij, g.normal(ki, kj), s.tolerance, c.x1, c.x2)) return;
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

double mean_dispersion(const SampledGrid& g, const GridPiece& piece) {
  check_piece(g, piece);
  const CentroidStencil s = centroid_stencil(g, piece.rect);
  MatrixX2d Q(piece.P.rows(), 2);
  return centroid_sweep(s, piece.P, Q, 1.0);
}

Eigen::VectorXd point_dispersion(const SampledGrid& g, const GridPiece& piece) {
  check_piece(g, piece);
  const CentroidStencil s = centroid_stencil(g, piece.rect);
  const int n = s.ni * s.nj;
  Eigen::VectorXd out = Eigen::VectorXd::Zero(n);
  if (n == 0) return out;
  CentroidScratch scratch;
  prepare_scratch(s, scratch);
  all_directions(s, piece.P.data(), scratch.dir.data());
  for (int p = 0; p < n; ++p) {
    double cx, cy, d;
    if (point_cluster(s, piece.P.data(), scratch.dir.data(), p, cx, cy, d)) out[p] = d;
  }
  return out;
}

std::vector<double> curve_dispersion(const SampledGrid& g, const GridPiece& piece) {
  const Eigen::VectorXd d = point_dispersion(g, piece);
  const IndexRect& r = piece.rect;
  std::vector<double> out(static_cast<size_t>(r.ni()), 0.0);
  for (int i = r.i0; i <= r.i1; ++i) {
    double sum = 0;
    for (int j = r.j0; j <= r.j1; ++j) sum += d[piece.local(i, j)];
    out[static_cast<size_t>(i - r.i0)] = sum / r.nj();
  }
  return out;
}

double piece_edge_error(const SampledGrid& g, const GridPiece& piece) {
  check_piece(g, piece);
  return piece_edge_error(piece_edges(g, piece.rect), piece.P);
}

TriMesh piece_mesh(const SampledGrid& g, const GridPiece& piece) {
  check_piece(g, piece);
  const IndexRect& r = piece.rect;
  const int ni = r.ni(), nj = r.nj();
  const double tol = coincidence_tolerance(g);
  TriMesh m;
  m.V.resize(static_cast<Eigen::Index>(ni) * nj, 3);
  for (int a = 0; a < ni; ++a)
    for (int b = 0; b < nj; ++b) m.V.row(a * nj + b) = g.M.row(g.index(r.i0 + a, r.j0 + b));
  auto same = [&](int x, int y) { return (m.V.row(x) - m.V.row(y)).norm() <= tol; };
  std::vector<Eigen::Vector3i> tris;
  tris.reserve(static_cast<size_t>(2 * std::max(0, ni - 1) * std::max(0, nj - 1)));
  for (int a = 1; a < ni; ++a)
    for (int b = 1; b < nj; ++b) {
      const int p = (a - 1) * nj + (b - 1), q = a * nj + (b - 1), c = (a - 1) * nj + b, d = a * nj + b;
      if (!same(p, q) && !same(q, c) && !same(p, c)) tris.emplace_back(p, q, c);
      if (!same(c, q) && !same(q, d) && !same(c, d)) tris.emplace_back(c, q, d);
    }
  m.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (size_t t = 0; t < tris.size(); ++t) m.F.row(static_cast<Eigen::Index>(t)) = tris[t].transpose();
  m.UV = piece.P;
  m.FUV = m.F;
  return m;
}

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
      for_each_candidate(i, j, avail, [&](int ki, int kj, int ri, int rj) {
        double x1, x2;
        if (!frame_coords(g.point(ri, rj), g.point(ki, kj), Mij, g.normal(ki, kj), tol, x1, x2)) return;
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

RelaxResult relax_piece(const SampledGrid& g, const GridPiece& piece, const RelaxOptions& opts) {
  check_piece(g, piece);
  if (opts.max_iterations < 0) throw InvalidInput(error_message("max_iterations", "must be >= 0"));
  if (!(opts.variation_threshold >= 0)) throw InvalidInput(error_message("variation_threshold", "must be >= 0"));
  if (opts.update == RelaxOptions::Update::Damped && !(opts.omega > 0 && opts.omega <= 1))
    throw InvalidInput(error_message("omega", "must be in (0, 1]"));
  if (!(opts.divergence_factor > 1)) throw InvalidInput(error_message("divergence_factor", "must be > 1"));
  if (opts.divergence_patience < 0) throw InvalidInput(error_message("divergence_patience", "must be >= 0"));
  if (opts.relaxation == RelaxOptions::Relaxation::Energy) return relax_piece_energy(g, piece, opts);

  RelaxResult res;
  res.piece = piece;
  const CentroidStencil s = centroid_stencil(g, piece.rect);
  const PieceEdges edges = piece_edges(g, piece.rect);
  const double floor = std::pow(1e-9 * std::max(edges.mean_len, s.tolerance), 2);
  const double omega = opts.update == RelaxOptions::Update::Damped ? opts.omega : 1.0;
  MatrixX2d P = piece.P, Q(P.rows(), 2), best = piece.P;
  // D(P^m) and Q = P^(m+1).
  CentroidScratch scratch;
  auto step = [&](const MatrixX2d& Pin, MatrixX2d& Qout) {
    if (opts.update != RelaxOptions::Update::GaussSeidel) return centroid_sweep(s, Pin, Qout, scratch, omega);
    const double d = centroid_sweep(s, Pin, Qout, scratch, 1.0);
    Qout = Pin;
    centroid_sweep_in_place(s, Qout, scratch);
    return d;
  };
  auto finish = [&](const MatrixX2d& Pfinal, int iterations, bool converged) {
    res.piece.P = Pfinal;
    res.piece.iterations = iterations;
    res.piece.converged = converged;
    return res;
  };
  double best_d = std::numeric_limits<double>::infinity();
  int rises = 0;
  for (int m = 0;; ++m) {
    check_cancel(opts.progress, "relax");
    const double d = step(P, Q);
    res.dispersion.push_back(d);
    res.edge_error.push_back(piece_edge_error(edges, P));
    if (m >= 1 && d > res.dispersion[static_cast<size_t>(m) - 1]) {
      ++rises;
    } else {
      rises = 0;
    }
    const bool blown = !std::isfinite(d) || (m >= 1 && d > opts.divergence_factor * best_d);
    if (blown || (opts.divergence_patience > 0 && rises >= opts.divergence_patience)) {
      res.diverged = true;
      res.best_iteration = 0;
      std::ostringstream os;
      os << "diverged at iteration " << m << ": dispersion " << d << " mm^2";
      if (blown) {
        os << " > " << opts.divergence_factor << " x best " << best_d;
      } else {
        os << " rose " << rises << " iterations in a row";
      }
      for (int k = 0; k < m; ++k)
        if (res.dispersion[static_cast<size_t>(k)] == best_d) {
          res.best_iteration = k;
          break;
        }
      os << "; best iterate " << res.best_iteration << " kept";
      res.piece.notes.push_back(os.str());
      return finish(best, m, false);
    }
    if (d < best_d) {
      best_d = d;
      best = P;
    }
    if (d <= floor) {
      res.best_iteration = m;
      return finish(P, m, true);
    }
    if (m == opts.max_iterations) {
      res.best_iteration = m;
      if (m > 0)
        res.piece.notes.push_back("max iterations reached (" + std::to_string(m) + ") before the stopping rule");
      return finish(P, m, m == 0);
    }
    // Iteration n = m + 1 just produced P^n from clusters of dispersion Dsp_n = D(P^m).
    if (m >= 1 && std::abs(d - res.dispersion[static_cast<size_t>(m) - 1]) < opts.variation_threshold * d) {
      const int n = m + 1;
      res.dispersion.push_back(centroid_sweep(s, Q, P, scratch, 1.0));
      res.edge_error.push_back(piece_edge_error(edges, Q));
      res.best_iteration = n;
      return finish(Q, n, true);
    }
    P.swap(Q);
  }
}

GridPiece develop_relax(const SampledGrid& g, const InitialCurve& c, const QuadMask& mask, const GrowOptions& grow,
                        const RelaxOptions& opts) {
  RelaxResult r = relax_piece(g, develop_centroid(g, c, mask, grow), opts);
  r.piece.dispersion = std::move(r.dispersion);
  r.piece.curve_dispersion = curve_dispersion(g, r.piece);
  return std::move(r.piece);
}

}  // namespace unfurl
