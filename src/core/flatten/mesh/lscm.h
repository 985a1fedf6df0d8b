#pragma once
/// Least squares conformal maps (Levy, Petitjean, Ray and Maillot, SIGGRAPH 2002), the mesh method
/// users know from libigl (lscm.h), CGAL (LSCM_parameterizer_3) and Blender ("Conformal" unwrap),
/// here for side-by-side comparison with Bennis' methods. For a triangle T with corners z_0, z_1, z_2
/// in an orthonormal frame of its plane (counter-clockwise, so complex numbers) and flat coordinates
/// U_k = u_k + i v_k, the residual
///
///   r_T = sum_k (z_{k+2} - z_{k+1}) U_k / sqrt(2 A_T)        (k mod 3)
///
/// vanishes exactly when T is mapped by an orientation-keeping similarity U = a z + b. The map
/// minimises E = sum_T |r_T|^2 (the conformal energy: Dirichlet energy minus flat area, up to a
/// factor), a sparse linear least-squares problem, with two vertices of each connected piece pinned:
/// the two farthest-apart vertices of its boundary (found by a double sweep). It is solved as the
/// Hermitian form of lscm_solver.h (n complex unknowns with the cotangent Laplacian's sparsity, the
/// same minimiser as the normal equations up to round-off). LSCM fixes the scale only
/// through the pins, so each piece is then scaled to make its flat area equal to its surface area: the
/// UVs are in mm on average, and an isometric piece (a developable mesh: a cylinder or cone strip of
/// planar quads) comes out isometric.
#include <array>
#include <string>
#include <vector>

#include "core/flatten/flattening.h"
#include "core/surface/sampled_grid.h"

namespace unfurl {

/// What flatten_lscm computes before it builds the Flattening.
struct LscmResult {
  MatrixX2d uv;                   ///< #V x 2, scaled, each piece in its own frame (0 for unused vertices)
  Eigen::VectorXi piece;          ///< #F component of each triangle
  std::vector<int> vertex_piece;  ///< #V component of each vertex (-1: in no triangle of positive area)
  int num_pieces = 0;
  std::vector<std::array<int, 2>> pins;  ///< per piece, the two pinned vertices
  int dropped = 0;                       ///< zero-area triangles left out of the energy
};

/// The LSCM solve of flatten_lscm (same preconditions and errors), for callers that need the pins;
/// LscmSolver (lscm_solver.h) keeps the factor for re-solves with the pins elsewhere.
LscmResult lscm_solve(const TriMesh& mesh);

class LscmSolver;

/// The LscmResult of a minimiser `uv` of E (#V x 2) over the pieces of `solver` (built on `mesh`):
/// each piece scaled about the origin so that its flat area equals its surface area, with the
/// pieces, their farthest pins and the dropped triangles of `solver`. What lscm_solve returns for
/// uv = solver.solve(solver.default_pin_uv()). Throws InvalidInput when uv or the solver does not
/// have #V rows or #F pieces, SolverError for a piece of no positive flat area.
LscmResult lscm_result(const TriMesh& mesh, const LscmSolver& solver, MatrixX2d uv);

/// LSCM of `mesh`, one piece per connected component (triangles sharing a vertex), the pieces laid
/// out as charts (layout_charts): `--pieces one`. The registry's lscm on a mesh (flatten_mesh)
/// defaults to automatic pieces (charts/auto_pieces.h) with lscm_solve on each. Result: mesh.V and mesh.F as given, one UV per vertex (FUV = F; a vertex
/// in no triangle of positive area gets UV 0), piece = component, uv_scale_is_physical = true (area
/// matched), notes with the pinned vertices. Triangles with area at most 1e-12 of the mean are left
/// out of the energy (counted in a note). Throws InvalidInput naming the reason for an empty mesh,
/// an index outside V, a non-finite coordinate, a component made only of zero-area triangles, a
/// component without boundary (a closed surface cannot be flattened in one piece: cut it first) or
/// one that is not a topological disc (Euler characteristic V - E + F other than 1: a tube, a
/// surface with holes, whose conformal map would overlap itself);
/// SolverError when the sparse system cannot be factored.
Flattening flatten_lscm(const TriMesh& mesh);

/// LSCM of a sampled surface: of open_grid_mesh(g) (seams and poles opened), expressed on the welded
/// vertices by weld_grid_flattening (open_grid.h). Throws as flatten_lscm.
Flattening flatten_lscm(const SampledGrid& g);

/// E above for flat coordinates `uv` (#V x 2, one per vertex of mesh.F), triangles of zero area left
/// out: 0 for a similarity of a planar mesh.
double lscm_energy(const TriMesh& mesh, const MatrixX2d& uv);

}  // namespace unfurl
