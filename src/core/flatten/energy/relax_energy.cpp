#include "core/flatten/energy/relax_energy.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/flatten/energy/local_global.h"

namespace unfurl {

namespace {

// The terms of E: one group per point i (its rotation R_i), one term per grid neighbour k of it in
// the piece, a = k, b = i (each grid edge twice, once from each end), with e_ik and w_ik.
LocalGlobalTerms energy_terms(const SampledGrid& g, const IndexRect& rect) {
  LocalGlobalTerms s;
  const int ni = rect.ni(), nj = rect.nj();
  s.group_start.assign(static_cast<size_t>(ni) * nj + 1, 0);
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
        s.a.push_back((ki - rect.i0) * nj + (kj - rect.j0));
        s.b.push_back(a * nj + b);
        s.e.push_back(e);
        s.w.push_back(chord > tol ? chord : 0.0);
      }
      s.group_start[static_cast<size_t>(a * nj + b) + 1] = s.num_terms();
    }
  const double mean_len = len_count > 0 ? len_sum / len_count : 0;
  // Weights 1 / d(M_i, M_k)^2 (relative chord errors); collapsed chords get the mean chord length.
  const double fallback = mean_len > 0 ? mean_len : 1.0;
  for (double& w : s.w) w = 1.0 / ((w > 0 ? w : fallback) * (w > 0 ? w : fallback));
  return s;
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
  LocalGlobalTerms terms = energy_terms(g, piece.rect);
  const CentroidStencil cs = centroid_stencil(g, piece.rect);
  const int n = piece.rect.ni() * piece.rect.nj();
  const double floor = static_cast<double>(terms.num_terms()) * 1e-18;
  MatrixX2d Q(piece.P.rows(), 2);
  CentroidScratch scratch;
  const PieceEdges edges = piece_edges(g, piece.rect);
  auto record = [&](const MatrixX2d& P, double E) {
    res.energy.push_back(E);
    res.dispersion.push_back(centroid_sweep(cs, P, Q, scratch, 1.0));
    res.edge_error.push_back(piece_edge_error(edges, P));
  };
  auto finish = [&](const MatrixX2d& P, int iterations, bool converged) {
    res.piece.P = P;
    res.piece.iterations = iterations;
    res.piece.converged = converged;
    res.best_iteration = iterations;
    return res;
  };
  const double E0 = local_global_energy(terms, piece.P);
  record(piece.P, E0);
  if (opts.max_iterations == 0 || E0 <= floor || n < 2) return finish(piece.P, 0, true);

  // Every point free but the pinned one: translation gauge (the fixed R_i fix the rotation).
  std::vector<bool> free(static_cast<size_t>(n), true);
  free[static_cast<size_t>(pinned_point(piece))] = false;
  const LocalGlobalSolver solver(std::move(terms), n, free);
  if (!solver.factored()) {
    res.piece.notes.push_back("energy relaxation: the Laplacian could not be factored (piece not connected)");
    return finish(piece.P, 0, false);
  }
  LocalGlobalOptions lg;
  lg.max_iterations = opts.max_iterations;
  lg.energy_tolerance = opts.energy_tolerance;
  lg.energy_floor = floor;
  lg.before_iterate = [&](int) { check_cancel(opts.progress, "relax energy"); };
  lg.on_iterate = [&](int, const MatrixX2d& P, double E) { record(P, E); };
  const LocalGlobalResult lr = solver.solve(piece.P, lg);
  switch (lr.stop) {
    case LocalGlobalResult::Stop::Converged:
      return finish(lr.U, lr.iterations, true);
    case LocalGlobalResult::Stop::MaxIterations:
      res.piece.notes.push_back("energy relaxation: max iterations reached (" + std::to_string(lr.iterations) + ")");
      return finish(lr.U, lr.iterations, false);
    case LocalGlobalResult::Stop::NonFinite:
    case LocalGlobalResult::Stop::SolveFailed:
      break;
  }
  res.piece.notes.push_back("energy relaxation: non-finite energy at iteration " + std::to_string(lr.iterations + 1));
  res.diverged = res.piece.diverged = true;
  return finish(piece.P, 0, false);
}

}  // namespace unfurl
