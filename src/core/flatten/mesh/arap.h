#pragma once
/// As-rigid-as-possible parameterization (Liu, Zhang, Xu, Gotsman and Gortler, "A local/global
/// approach to mesh parameterization", SGP 2008), the method of CGAL's ARAP_parameterizer_3 and
/// libigl's arap, for comparison with Bennis' methods: with x_i^t the corners of triangle t in its own
/// plane (triangle_frame.h) and theta_k^t its angles,
///
///   E(U) = min over R_t in SO(2) of  1/2 sum_t sum_k cot(theta_k^t) |(u_a - u_b) - R_t (x_a - x_b)|^2
///
/// (a, b the corners of the edge opposite corner k), the squared distance of every triangle's
/// Jacobian from the nearest rotation, area weighted. Minimised by local/global alternation from the
/// LSCM map (lscm.h): the local step fits each R_t in closed form, the global step solves the
/// cotangent Laplacian system (factored once) with one vertex of each piece held. E never increases.
/// ARAP keeps lengths where it can, so the UVs are in mm without rescaling; E = 0 for a developable
/// mesh (its exact development).
#include <vector>

#include "core/flatten/energy/local_global.h"
#include "core/flatten/flattening.h"
#include "core/flatten/progress.h"
#include "core/surface/sampled_grid.h"

namespace unfurl {

/// Where ARAP's iteration starts (arap_solve).
enum class ArapStart {
  /// OneFactor, falling back to Lscm when its solve fails or its result has a flipped triangle
  /// (then the result with fewer flipped triangles, ties to the lower E); Lscm for max_iterations
  /// 0 and for intrinsically flat meshes (every interior vertex's angles sum to 2 pi within 1e-9:
  /// LSCM is their exact development, from which ARAP stops at once).
  Automatic,
  /// The LSCM map (lscm.h): its own complex factor, then ARAP's real one.
  Lscm,
  /// LSCM's system H_ff z_f = -H_fp z_p (lscm_solver.h, the same pins) with H_ff replaced by its real
  /// part over ARAP's unknowns, which is ARAP's own cotangent Laplacian: one solve of two right-hand
  /// sides with the factor the iteration keeps (one preconditioned step towards LSCM; far from
  /// conformal, often folded, but ARAP untangles it to the same minimum: bench/README.md, "Fourth
  /// pass"). One factorisation in all instead of two.
  OneFactor,
};

struct ArapOptions {
  int max_iterations = 1000;       ///< 0: the start (ArapStart::Automatic: the LSCM map), unchanged
  double energy_tolerance = 1e-6;  ///< stop when E_(n-1) - E_n <= energy_tolerance * E_n
  /// Progress and cancellation (optional): fraction 0.1 once the LSCM start is solved and the
  /// Laplacian factored, then 0.1 + 0.9 n / max_iterations after iterate n; Cancelled when raised.
  Progress* progress = nullptr;
  ArapStart start = ArapStart::Automatic;  ///< where the iteration starts
};

struct ArapResult {
  MatrixX2d uv;  ///< #V x 2, where the iteration left each piece (flatten_arap lays them out; 0 for unused vertices)
  Eigen::VectorXi piece;  ///< #F component of each triangle
  int num_pieces = 0;
  std::vector<double> energy;  ///< E / surface area (dimensionless) of the start and every iterate
  int iterations = 0;
  bool converged = false;  ///< the tolerance was met (false: stopped at max_iterations)
  ArapStart start = ArapStart::Lscm;  ///< the start the result came from (Lscm or OneFactor)
  bool fell_back = false;  ///< Automatic only: OneFactor was tried and the LSCM start run after it
};

/// The terms of E above for the local/global solver (energy/local_global.h): one group per triangle of
/// positive area (faces_with_area), one term per side, a and b the rows `corners(f, k+1)` and
/// `corners(f, k+2)` of the flat points, w = cot(theta_k^f), e = the side in the triangle's plane
/// (triangle_frame.h). `corners` is #F x 3: mesh.F for one flat point per vertex, a chart's FUV where
/// its texture coordinates are split. `area_used` (optional) receives the area of the triangles used (mm^2).
LocalGlobalTerms arap_terms(const TriMesh& mesh, const MatrixX3i& corners, double* area_used = nullptr);

/// Local/global ARAP of `mesh` from opts.start (by default a start solved with ARAP's own factor,
/// the LSCM map where that fails or folds); one piece per connected component (one held vertex
/// each, its first LSCM pin), laid out as charts by flatten_arap. Preconditions and errors as
/// flatten_lscm (a closed surface or a non-disc is refused); InvalidInput for max_iterations < 0 or
/// a negative tolerance; SolverError when the Laplacian cannot be factored or, from the LSCM start,
/// a global step fails.
ArapResult arap_solve(const TriMesh& mesh, const ArapOptions& opts = {});

/// arap_solve as a Flattening (`--pieces one`; the registry's arap on a mesh defaults to automatic
/// pieces, charts/auto_pieces.h, with arap_solve on each) (V, F as given, FUV = F, uv_scale_is_physical, iterations, converged,
/// notes with the energy).
Flattening flatten_arap(const TriMesh& mesh, const ArapOptions& opts = {});

/// ARAP of a sampled surface: of open_grid_mesh(g), expressed on the welded vertices (open_grid.h).
Flattening flatten_arap(const SampledGrid& g, const ArapOptions& opts = {});

}  // namespace unfurl
