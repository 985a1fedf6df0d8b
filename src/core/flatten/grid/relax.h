#pragma once
/// The relaxation technique of Bennis, Vezien and Igelsias 1991, section 4: a development that keeps
/// the geodesic curvature in both directions (section 4.1, Figure 10; develop_centroid.h), then a
/// relaxation that moves every point to the centroid of its twelve angle-preserver candidates
/// (centroid_stencil.h) until the mean dispersion (dispersion.h) stops changing (section 4.2,
/// Figure 11). An energy-based relaxation with a stated, monotonically decreasing energy is offered
/// beside the paper's centroid rule (relax_energy.h).
///
/// Grid methods work on u-family initial curves (grid_piece.h); transpose the grid for v curves.
#include <string>
#include <vector>

// The pieces of section 4, included so that relax.h alone still declares all of them.
#include "core/flatten/grid/centroid_stencil.h"
#include "core/flatten/grid/develop_centroid.h"
#include "core/flatten/grid/dispersion.h"
#include "core/flatten/grid/grid_piece.h"
#include "core/flatten/grid/piece_edge_error.h"
#include "core/flatten/grid/piece_mesh.h"
#include "core/flatten/progress.h"
#include "core/surface/sampled_grid.h"

namespace unfurl {

/// Options of relax_piece: which relaxation, its update rule, and its stopping and divergence rules.
struct RelaxOptions {
  /// Centroid: the paper's rule (section 4.2). Energy: the local/global minimisation of relax_energy.h.
  /// Energy is the default: it lowers a stated energy at every iteration and converges (Anderson-
  /// accelerated, energy/local_global.h). The paper's centroid rule has no stable fixed point and
  /// diverges on curved pieces (see the comment at divergence_factor); it stays available by name.
  enum class Relaxation { Centroid, Energy };
  /// How the centroid rule updates the points of iteration n:
  /// Jacobi (the paper's): P^n_ij = c_ij(P^(n-1)), every candidate from iteration n-1;
  /// Damped: P^n_ij = (1 - omega) P^(n-1)_ij + omega c_ij(P^(n-1));
  /// GaussSeidel: in place, row by row (local row order), each centroid from the newest points.
  enum class Update { Jacobi, Damped, GaussSeidel };

  Relaxation relaxation = Relaxation::Energy;
  Update update = Update::Jacobi;
  double omega = 0.5;  ///< Damped only, in (0, 1]
  /// Centroid stopping rule of section 4.2: stop after iteration n >= 2 when
  /// |Dsp_n - Dsp_(n-1)| / Dsp_n < variation_threshold, Dsp_n the mean dispersion of the clusters
  /// that gave iterate n (so Dsp_n = RelaxResult::dispersion[n-1]). 0 never stops early.
  double variation_threshold = 1e-3;
  int max_iterations = 1000;  ///< 0: return the piece unrelaxed (histories still filled)
  /// Centroid divergence rule: iteration n diverges when the dispersion of iterate n is not finite or
  /// exceeds divergence_factor times the lowest dispersion seen so far, or when the dispersion has
  /// risen divergence_patience iterations in a row (0 disables the latter). The best iterate (lowest
  /// dispersion) is returned with converged = false. Infinity disables the factor test. (The centroid
  /// map has no stable fixed point: linearised at an exact development, Jacobi multiplies the
  /// checkerboard mode by -4/3 per iteration, and every rule amplifies smooth diagonal shear slowly;
  /// see bench/README.md, "Relaxation study (issue 3)".)
  double divergence_factor = 2.0;
  int divergence_patience = 5;
  /// Energy stopping rule: stop when (E_(n-1) - E_n) <= energy_tolerance * E_n.
  double energy_tolerance = 1e-6;
  /// Optional hook, checked before every centroid iteration (throws Cancelled). Not owned.
  const Progress* progress = nullptr;
};

/// Outcome of relax_piece. Histories have one entry per iterate 0..piece.iterations of the returned
/// run (entry 0 is the input piece); after a divergence they run up to the diverging iterate.
struct RelaxResult {
  GridPiece piece;                 ///< relaxed piece: same rect, P of the returned iterate
  std::vector<double> dispersion;  ///< mean dispersion Dsp of each iterate (mean_dispersion), mm^2
  std::vector<double> edge_error;  ///< mean relative edge-length error of each iterate (piece_edge_error)
  std::vector<double> energy;      ///< Energy only: E of relax_energy.h of each iterate (dimensionless)
  bool diverged = false;
  int best_iteration = 0;  ///< iterate returned (== piece.iterations unless diverged)
};

/// Relaxes the flat points of a piece of g (section 4.2, or the energy of relax_energy.h when
/// opts.relaxation is Energy). Centroid: iteration n replaces every P_ij by the centroid of its (up to
/// twelve) candidates, computed from iteration n-1 (opts.update chooses Jacobi, Damped, Gauss-Seidel),
/// and stops by the rule of RelaxOptions::variation_threshold (converged = true), or when
/// max_iterations is reached (converged = false, last iterate, note "max iterations reached"), or on
/// divergence (converged = false, diverged = true, best iterate, note "diverged at iteration n").
/// A dispersion already below (1e-9 * mean edge length)^2 counts as converged (developable
/// surfaces). piece.iterations is the number of iterations done. Throws InvalidInput when the rect
/// is outside g, P has the wrong size, or an option is out of range.
RelaxResult relax_piece(const SampledGrid& g, const GridPiece& piece, const RelaxOptions& opts = {});

/// Section 4 in full: develop_centroid followed by relax_piece (RelaxResult::piece).
GridPiece develop_relax(const SampledGrid& g, const InitialCurve& c, const QuadMask& mask, const GrowOptions& grow,
                        const RelaxOptions& opts = {});

}  // namespace unfurl
