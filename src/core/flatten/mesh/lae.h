#pragma once
/// Flattening by the modified length-area energy (LAE) of Azariadis and Sapidis 2005, section 5.1
/// (eqs. 38-40; length_area_energy.h): E = a E_length + (1 - a) E_area, minimised over the flat
/// vertices of each piece by Gauss-Newton / Levenberg-Marquardt steps (flip_free_newton.h), exact
/// Newton steps in the tail (below): E is a
/// sum of weighted squared residuals, l^2 - L^2 per edge and 2a_t - 2A_t per triangle, each
/// quadratic in the flat points, so its Gauss-Newton matrix J^T W J is positive semi-definite and
/// has the sparsity of the vertex adjacency (length_area_hessian.h, with the exact Hessian of
/// stretched edges). It is factored by a sparse Cholesky whose symbolic analysis is made once per
/// piece (sparse_psd_solver.h: CHOLMOD's supernodal factor on large pieces), each step stays below
/// 0.9 of the largest step before a triangle flips (max_flip_free_step) and is accepted by Armijo
/// backtracking on E plus the fold barrier. The start has no flipped triangle:
///
/// - the Tutte embedding of the piece (tutte_embedding.h, mean-value weights, on a circle of the
///   piece's surface area), a bijection onto a convex disc, always available;
/// - or the piece's LSCM map (lscm.h, scaled to the surface area) when every used triangle of it has
///   positive signed area and its E is lower than the Tutte start's (the rule of LaeOptions::Start::
///   Automatic; LSCM is conformal, so it is usually far closer to the minimum than Tutte's disc).
///
/// Every iterate keeps every triangle positively oriented, so the result has no flipped triangle
/// whatever a. E itself charges a collapsed triangle only a finite amount, so where E's own minimum
/// would fold (the reason the paper tunes a: 0.2 on its landscape, 0.5 by default) a flip-free line
/// search alone stalls against the fold with ever shorter steps; the minimisation therefore adds the
/// fold barrier of fold_barrier.h, zero on every triangle keeping at least a tenth of its area (its
/// C^2 shape, FoldBarrier::Shape::Smooth). Where E's minimum keeps every triangle above that (the
/// landscape at a = 0.2), the result is E's minimum unchanged; elsewhere the triangles the barrier
/// holds are counted in a note (LaeResult::held) and the energies reported are E's alone.
///
/// The Newton model (length_area_hessian.h) is the projected one (positive semi-definite) while the
/// steps still lower E + B by at least 1e-4 of it each, then E + B's exact Hessian (its negative
/// curvature included; the damping mu grows until it factors): pressed against the barrier, E + B
/// curves down along the slides of held triangles, which the projected model, stiffer there, turns
/// into a long linear tail of short steps (issue 13: 300 steps at 100k faces with the projected
/// model and the log-squared barrier, 140 with this; bench/README.md, "Every mesh method at 10k,
/// 100k and 1M faces"). The stopping rule is the same throughout. Lengths are kept where they can be, so
/// the UVs are in mm; E = 0 exactly for an isometric development of a developable mesh. (Until issue
/// 13 the minimiser was flip_free_lbfgs.h's L-BFGS: ten to a hundred times more iterations, to the
/// same or a higher E on the shoe last and corpus discs, a neighbouring minimum 0.1-0.2 % lower on
/// Table 1's landscape; bench/README.md, "Table 1 of the second seed".)
#include <string>
#include <vector>

#include "core/flatten/flattening.h"
#include "core/flatten/progress.h"
#include "core/surface/sampled_grid.h"

namespace unfurl {

struct LaeOptions {
  enum class Start { Automatic, Tutte, Lscm };
  double alpha = 0.5;         ///< a of eq. 38, in (0, 1]: the weight of the length term
  int max_iterations = 1000;  ///< Newton iterations at most per piece (0: the start, unchanged)
  /// Stop when the Newton step predicts a decrease of at most tolerance * E (or E / area
  /// reaches 1e-18).
  double tolerance = 1e-8;
  /// Automatic: LSCM when flip-free and lower in E, else Tutte; Tutte: always Tutte; Lscm: LSCM when
  /// flip-free, else Tutte (with a note).
  Start start = Start::Automatic;
  /// Progress and cancellation (optional): fraction after each piece's start and iterations.
  Progress* progress = nullptr;
};

struct LaeResult {
  MatrixX2d uv;           ///< #V x 2, each piece in its own frame (0 for unused vertices)
  Eigen::VectorXi piece;  ///< #F component of each triangle
  int num_pieces = 0;
  std::vector<std::string> start;  ///< per piece: "lscm" or "tutte"
  /// Per piece, E / surface area (dimensionless) of the start and every iterate.
  std::vector<std::vector<double>> energy;
  int iterations = 0;      ///< the most of any piece
  bool converged = false;  ///< every piece met the tolerance (or the energy floor)
  int capped_steps = 0;    ///< iterations whose step the flip-free bound cut, over all pieces
  int factorizations = 0;  ///< numeric Cholesky factorisations, over all pieces
  int held = 0;            ///< triangles keeping under a tenth of their area, held by the fold barrier
  std::vector<int> piece_iterations, piece_held;  ///< per piece: iterations, triangles held
  std::vector<bool> piece_converged;              ///< per piece: the tolerance was met
  /// Per piece: the iteration from which the Newton model was E + B's exact Hessian (-1: never).
  std::vector<int> piece_exact_from;
};

/// LAE of `mesh`, one piece per connected component. Preconditions and errors as flatten_lscm (empty
/// mesh, bad index or coordinate, closed surface, non-disc: InvalidInput); InvalidInput for alpha
/// outside (0, 1], max_iterations < 0 or a negative tolerance; SolverError when no flip-free start
/// can be made (a Tutte embedding that rounding folded) or a damped system cannot be factored.
LaeResult lae_solve(const TriMesh& mesh, const LaeOptions& opts = {});

/// lae_solve as a Flattening (V, F as given, FUV = F, uv_scale_is_physical), one chart per piece
/// with its own iterations, converged and a note of its start and energy (E / area, first and
/// last) and held triangles; a note on the whole with a, the most iterations and the held count.
Flattening flatten_lae(const TriMesh& mesh, const LaeOptions& opts = {});

/// LAE of a sampled surface: of open_grid_mesh(g), expressed on the welded vertices (open_grid.h).
Flattening flatten_lae(const SampledGrid& g, const LaeOptions& opts = {});

}  // namespace unfurl
