#include "core/flatten/grid/relax.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "core/error.h"
#include "core/flatten/energy/relax_energy.h"
#include "core/flatten/grid/check_piece.h"

namespace unfurl {

RelaxResult relax_piece(const SampledGrid& g, const GridPiece& piece, const RelaxOptions& opts) {
  detail::check_piece(g, piece);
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
      res.piece.diverged = true;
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
