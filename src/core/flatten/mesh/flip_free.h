#pragma once
/// A flip-free one-piece flattening of a disc: the symmetric Dirichlet energy (energy/symmetric_dirichlet.h;
/// Smith and Schaefer 2015) minimised from Tutte's embedding (tutte_embedding.h, mean-value weights on
/// a circle, scaled to the size that minimises the energy) by projected Newton steps (Teran et al. 2005): each step
/// solves the per-triangle positive semi-definite Hessian system (a sparse Cholesky factorisation whose symbolic
/// analysis is made once: sparse_psd_solver.h, CHOLMOD's supernodal factor on large meshes) and searches along it below
/// 0.8 times the flip-free bound of flip_free_step.h, with Armijo backtracking. The start has no flipped triangle
/// (Floater 2003) and no step reaches one, so neither does the result: flip-free by construction, where LSCM and ARAP
/// fold on real scans. The energy is scale-aware (its minimum is an isometry), so the UVs are in mm.
/// libigl's SLIM (Rabinovich et al. 2017) minimises the same energy from the
/// same kind of start by a reweighted local/global proxy; projected Newton takes fewer, dearer steps.
#include <vector>

#include "core/flatten/flattening.h"
#include "core/flatten/mesh/tutte_embedding.h"
#include "core/flatten/progress.h"
#include "core/surface/sampled_grid.h"

namespace unfurl {

struct FlipFreeOptions {
  int max_iterations = 200;  ///< Newton steps at most (0: the scaled Tutte start)
  /// Stop when, on two steps in a row, neither the step's decrease d_n = E_(n-1) - E_n nor the decrease
  /// still to come, estimated as the rest of a geometric series, d_n r / (1 - r) with r = d_n / d_(n-1)
  /// (Aitken's extrapolation of a linearly converging sequence; none after the first step or where
  /// r >= 1), exceeds energy_tolerance (E_n - 4 A): relative to the excess over an isometry's energy
  /// 4 A (A the surface area), so that a developable disc converges to its development. Projected
  /// Newton converges linearly near the minimum (the clamped Hessian is not E's), where the estimate
  /// follows the true remainder; the decrease itself, and the second step, keep a run going across a
  /// slow stretch that two fast steps before it hide from the estimate. Measured against runs to the
  /// end (tolerance 0) on 15 discs: the energy left at the stop was at most 0.8 times the tolerance's
  /// share of the excess (a cone tip; 0.01 on the 8k-vertex head scan);
  /// tests/core/flatten/mesh/flip_free_stop_test.cpp.
  double energy_tolerance = 1e-4;
  TutteWeights start = TutteWeights::mean_value;  ///< the weights of the Tutte start (tutte_embedding.h)
  bool extrapolate = true;  ///< after an accepted full step, try doubling it while E falls (below the bound)
  /// Progress and cancellation (optional): fraction 0.1 once the start is made, then
  /// 0.1 + 0.9 n / max_iterations after step n; Cancelled when raised.
  Progress* progress = nullptr;
};

struct FlipFreeResult {
  MatrixX2d uv;                ///< #V x 2, mm (0 for vertices in no face)
  std::vector<double> energy;  ///< E / surface area (>= 4, 4 for an isometry) of the start and every iterate
  int iterations = 0;
  /// The tolerance was met, or no step could lower E further where its decrease along the Newton
  /// step is below 1e-9 E (a minimum up to rounding); false: max_iterations reached, or stuck.
  bool converged = false;
  int faces_left_out = 0;  ///< faces without area: not in the energy, kept unflipped all the same
};

/// The flip-free map of the topological disc `disc` (one component, one boundary loop, edge manifold).
/// Throws InvalidInput with a one-line reason for anything else (tutte_embedding's checks: a closed
/// surface, holes, several components...), for a mesh whose faces all lack area, for
/// max_iterations < 0 or a negative tolerance; SolverError when a Newton system cannot be factored or
/// the start is degenerate in floating point.
FlipFreeResult flip_free_solve(const TriMesh& disc, const FlipFreeOptions& opts = {});

/// flip_free_solve as a Flattening: one chart (V, F as given, FUV = F), uv_scale_is_physical,
/// iterations, converged, a note with the energy.
Flattening flatten_flipfree(const TriMesh& disc, const FlipFreeOptions& opts = {});

/// The flip-free map of a sampled surface: of open_grid_mesh(g), expressed on the welded vertices
/// (open_grid.h). Throws as flatten_flipfree (a grid that opens into a disc is needed).
Flattening flatten_flipfree(const SampledGrid& g, const FlipFreeOptions& opts = {});

}  // namespace unfurl
