#pragma once
/// Tutte's barycentric embedding of a disc mesh (Tutte 1963; Floater, "Parametrization and smooth
/// approximation of surface triangulations", CAGD 1997, and "Mean value coordinates", CAGD 2003):
/// the boundary loop is fixed on a convex polygon and every interior vertex i is placed at a convex
/// combination of its neighbours,
///
///   sum_j w_ij (u_i - u_j) = 0,   w_ij > 0,
///
/// a sparse linear system. With positive weights and a strictly convex boundary polygon the map is a
/// bijection onto the polygon: no triangle is flipped or degenerate (Floater 2003, Theorem 1; in
/// floating point, up to the triangles rounding makes of area about 1e-16 of the disc). Cotangent
/// (harmonic) weights can be negative and lose the guarantee; uniform and mean-value weights cannot.
/// It is the flip-free start of the symmetric Dirichlet method (symmetric_dirichlet.h).
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// The weights w_ij of the interior rows.
enum class TutteWeights {
  uniform,     ///< w_ij = 1 (Tutte 1963): symmetric, the graph Laplacian
  mean_value,  ///< w_ij = (tan(a_ij / 2) + tan(b_ij / 2)) / |x_i - x_j| (Floater 2003, eq. 5.1), a_ij and
               ///< b_ij the angles at i of the two triangles on edge ij: closer to conformal, not symmetric
};

struct TutteOptions {
  TutteWeights weights = TutteWeights::mean_value;
  /// Radius of the boundary circle (mm); 0 picks sqrt(surface area / pi), a circle of the surface's area.
  double radius = 0;
};

/// Tutte embedding of the topological disc `disc` with its boundary loop (boundary_loops, surface to
/// the left) on a circle, each boundary vertex at the angle proportional to its arc length along the
/// loop, counter-clockwise, so the faces keep positive signed area. Result #V x 2 (mm), centred on the
/// origin; vertices in no face get 0. Faces of zero area or edges of zero length (where mean-value
/// weights are undefined) get the uniform weight 1 / mean edge length instead, still positive.
/// Throws InvalidInput with the reason when `disc` is not one edge-connected, edge-manifold
/// topological disc (no face, an index outside V, a non-finite coordinate, a repeated index in a
/// face, an edge on three faces, a closed surface, several boundary loops or components, Euler
/// characteristic other than 1) or the radius is negative; SolverError when the system cannot be solved.
MatrixX2d tutte_embedding(const TriMesh& disc, const TutteOptions& opts = {});

/// Tutte embedding with the boundary given: `loop` the boundary vertices in order (as
/// boundary_loops(disc)[0], surface to the left) and `boundary_uv` (#loop x 2) their places, a convex
/// polygon run counter-clockwise (collinear consecutive corners allowed only where no face has its
/// three corners on that side). Throws InvalidInput as above, and when `loop` is not the disc's
/// boundary loop (as a cyclic sequence) or the polygon is not convex and counter-clockwise.
MatrixX2d tutte_embedding(const TriMesh& disc, const std::vector<int>& loop, const MatrixX2d& boundary_uv,
                          TutteWeights weights = TutteWeights::mean_value);

}  // namespace unfurl
