#include "core/flatten/relax_energy.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "core/error.h"

namespace unfurl {

namespace {

// Directed edges i -> k of the piece (each grid edge twice), CSR by i, with e_ik.
struct EnergyStencil {
  int n = 0;
  std::vector<int> start, k;
  std::vector<Eigen::Vector2d> e;
  std::vector<double> w;
  double mean_len = 0;
};

EnergyStencil energy_stencil(const SampledGrid& g, const IndexRect& rect) {
  EnergyStencil s;
  const int ni = rect.ni(), nj = rect.nj();
  s.n = ni * nj;
  s.start.assign(static_cast<size_t>(s.n) + 1, 0);
  const double tol = coincidence_tolerance(g);
  static constexpr int di[4] = {-1, 0, 1, 0}, dj[4] = {0, 1, 0, -1};
  double len_sum = 0;
  int len_count = 0;
  for (int a = 0; a < ni; ++a)
    for (int b = 0; b < nj; ++b) {
      const int i = rect.i0 + a, j = rect.j0 + b;
      const Eigen::Vector3d Mi = g.point(i, j), n = g.normal(i, j);
      // Tangent frame: t1 from the first usable neighbour direction, t2 = n x t1.
      Eigen::Vector3d t1 = Eigen::Vector3d::Zero();
      for (int q = 0; q < 4 && t1.isZero(); ++q) {
        if (!rect.contains(i + di[q], j + dj[q])) continue;
        const Eigen::Vector3d d = g.point(i + di[q], j + dj[q]) - Mi;
        const Eigen::Vector3d t = d - d.dot(n) * n;
        if (t.norm() > tol) t1 = t.normalized();
      }
      if (t1.isZero()) t1 = n.unitOrthogonal();
      const Eigen::Vector3d t2 = n.cross(t1);
      for (int q = 0; q < 4; ++q) {
        const int ki = i + di[q], kj = j + dj[q];
        if (!rect.contains(ki, kj)) continue;
        const Eigen::Vector3d d = g.point(ki, kj) - Mi;
        const double chord = d.norm();
        const Eigen::Vector3d t = d - d.dot(n) * n;
        const double lt = t.norm();
        Eigen::Vector2d e = Eigen::Vector2d::Zero();
        if (chord > tol) {
          if (!(lt > tol)) continue;  // neighbour along the normal: no tangent direction to keep
          e = (chord / lt) * Eigen::Vector2d(t.dot(t1), t.dot(t2));
          len_sum += chord;
          ++len_count;
        }
        s.k.push_back((ki - rect.i0) * nj + (kj - rect.j0));
        s.e.push_back(e);
        s.w.push_back(chord > tol ? chord : 0.0);
      }
      s.start[static_cast<size_t>(a * nj + b) + 1] = static_cast<int>(s.k.size());
    }
  s.mean_len = len_count > 0 ? len_sum / len_count : 0;
  // Weights 1 / d(M_i, M_k)^2 (relative chord errors); collapsed chords get the mean chord length.
  const double fallback = s.mean_len > 0 ? s.mean_len : 1.0;
  for (double& w : s.w) w = 1.0 / ((w > 0 ? w : fallback) * (w > 0 ? w : fallback));
  return s;
}

// Local step: best rotation per point; returns E(P) = min_R E(P, R).
double fit_rotations(const EnergyStencil& s, const MatrixX2d& P, std::vector<Eigen::Matrix2d>& R) {
  double E = 0;
  for (int i = 0; i < s.n; ++i) {
    Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
    const Eigen::Vector2d Pi = P.row(i).transpose();
    for (int c = s.start[static_cast<size_t>(i)]; c < s.start[static_cast<size_t>(i) + 1]; ++c)
      S += s.w[static_cast<size_t>(c)] * (P.row(s.k[static_cast<size_t>(c)]).transpose() - Pi) *
           s.e[static_cast<size_t>(c)].transpose();
    // argmax_R tr(R^T S) over SO(2): R = rot(theta), theta = atan2(S10 - S01, S00 + S11).
    const double a = S(0, 0) + S(1, 1), b = S(1, 0) - S(0, 1);
    const double r = std::hypot(a, b);
    Eigen::Matrix2d Ri = Eigen::Matrix2d::Identity();
    if (r > 0) Ri << a / r, -b / r, b / r, a / r;
    R[static_cast<size_t>(i)] = Ri;
    for (int c = s.start[static_cast<size_t>(i)]; c < s.start[static_cast<size_t>(i) + 1]; ++c)
      E += s.w[static_cast<size_t>(c)] *
           (P.row(s.k[static_cast<size_t>(c)]).transpose() - Pi - Ri * s.e[static_cast<size_t>(c)]).squaredNorm();
  }
  return E;
}

int pinned_point(const GridPiece& piece) {
  const IndexRect& r = piece.rect;
  const int i = std::clamp(piece.curve.index, r.i0, r.i1);
  const int j = (r.j0 + r.j1) / 2;
  return piece.local(i, j);
}

}  // namespace

double relax_energy(const SampledGrid& g, const GridPiece& piece) {
  const RelaxResult r = relax_piece_energy(g, piece, {.max_iterations = 0});
  return r.energy.front();
}

RelaxResult relax_piece_energy(const SampledGrid& g, const GridPiece& piece, const RelaxOptions& opts) {
  const IndexRect& rc = piece.rect;
  if (rc.i0 < 0 || rc.j0 < 0 || rc.i1 >= g.nu || rc.j1 >= g.nv || rc.i1 < rc.i0 || rc.j1 < rc.j0 ||
      piece.P.rows() != static_cast<Eigen::Index>(rc.ni()) * rc.nj() || !piece.P.allFinite())
    throw InvalidInput(error_message("relax_piece_energy", "piece rect outside the grid or P of the wrong size"));
  RelaxResult res;
  res.piece = piece;
  if (!(opts.energy_tolerance >= 0)) throw InvalidInput(error_message("energy_tolerance", "must be >= 0"));
  if (opts.max_iterations < 0) throw InvalidInput(error_message("max_iterations", "must be >= 0"));
  const EnergyStencil s = energy_stencil(g, piece.rect);
  const CentroidStencil cs = centroid_stencil(g, piece.rect);
  const int n = s.n;
  const double floor = static_cast<double>(s.k.size()) * 1e-18;
  MatrixX2d P = piece.P, Q(piece.P.rows(), 2);
  CentroidScratch scratch;
  const PieceEdges edges = piece_edges(g, piece.rect);
  auto record = [&](double E) {
    res.energy.push_back(E);
    res.dispersion.push_back(centroid_sweep(cs, P, Q, scratch, 1.0));
    res.edge_error.push_back(piece_edge_error(edges, P));
  };
  std::vector<Eigen::Matrix2d> R(static_cast<size_t>(n), Eigen::Matrix2d::Identity());
  double E = fit_rotations(s, P, R);
  record(E);
  auto finish = [&](int iterations, bool converged) {
    res.piece.P = P;
    res.piece.iterations = iterations;
    res.piece.converged = converged;
    res.best_iteration = iterations;
    return res;
  };
  if (opts.max_iterations == 0 || E <= floor || n < 2) return finish(0, true);

  // Laplacian of E in P with the pinned point eliminated: sum_b W_ab (P_a - P_b) = rhs_a.
  const int pin = pinned_point(piece);
  std::vector<int> col(static_cast<size_t>(n), -1);
  for (int i = 0, c = 0; i < n; ++i)
    if (i != pin) col[static_cast<size_t>(i)] = c++;
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(s.k.size() * 4);
  for (int i = 0; i < n; ++i)
    for (int c = s.start[static_cast<size_t>(i)]; c < s.start[static_cast<size_t>(i) + 1]; ++c) {
      const int k = s.k[static_cast<size_t>(c)];
      // Term |P_k - P_i - R_i e_ik|^2: adds 1 to (i,i), (k,k) and -1 to (i,k), (k,i).
      const int ci = col[static_cast<size_t>(i)], ck = col[static_cast<size_t>(k)];
      const double w = s.w[static_cast<size_t>(c)];
      if (ci >= 0) trip.emplace_back(ci, ci, w);
      if (ck >= 0) trip.emplace_back(ck, ck, w);
      if (ci >= 0 && ck >= 0) {
        trip.emplace_back(ci, ck, -w);
        trip.emplace_back(ck, ci, -w);
      }
    }
  Eigen::SparseMatrix<double> L(n - 1, n - 1);
  L.setFromTriplets(trip.begin(), trip.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  ldlt.compute(L);
  if (ldlt.info() != Eigen::Success) {
    res.piece.notes.push_back("energy relaxation: the Laplacian could not be factored (piece not connected)");
    return finish(0, false);
  }
  Eigen::MatrixXd rhs(n - 1, 2), X(n - 1, 2);
  const Eigen::Vector2d Ppin = P.row(pin).transpose();
  for (int it = 1;; ++it) {
    check_cancel(opts.progress, "relax energy");
    // Global step: gradient of sum |P_k - P_i - R_i e_ik|^2 in P set to zero.
    rhs.setZero();
    for (int i = 0; i < n; ++i)
      for (int c = s.start[static_cast<size_t>(i)]; c < s.start[static_cast<size_t>(i) + 1]; ++c) {
        const int k = s.k[static_cast<size_t>(c)];
        const double w = s.w[static_cast<size_t>(c)];
        const Eigen::Vector2d re = w * (R[static_cast<size_t>(i)] * s.e[static_cast<size_t>(c)]);
        const int ci = col[static_cast<size_t>(i)], ck = col[static_cast<size_t>(k)];
        if (ck >= 0) {
          rhs.row(ck) += re.transpose();
          if (ci < 0) rhs.row(ck) += w * Ppin.transpose();
        }
        if (ci >= 0) {
          rhs.row(ci) -= re.transpose();
          if (ck < 0) rhs.row(ci) += w * Ppin.transpose();
        }
      }
    X = ldlt.solve(rhs);
    for (int i = 0; i < n; ++i) {
      const int ci = col[static_cast<size_t>(i)];
      if (ci >= 0) P.row(i) = X.row(ci);
    }
    P.row(pin) = Ppin.transpose();
    const double E_prev = E;
    E = fit_rotations(s, P, R);
    record(E);
    if (!std::isfinite(E)) {
      res.piece.notes.push_back("energy relaxation: non-finite energy at iteration " + std::to_string(it));
      P = piece.P;
      return finish(0, false);
    }
    if (E <= floor || E_prev - E <= opts.energy_tolerance * E) return finish(it, true);
    if (it == opts.max_iterations) {
      res.piece.notes.push_back("energy relaxation: max iterations reached (" + std::to_string(it) + ")");
      return finish(it, false);
    }
  }
}

}  // namespace unfurl
