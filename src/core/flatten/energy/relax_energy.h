#pragma once
/// Energy-based relaxation of a grid piece, an alternative to the centroid rule of
/// Bennis et al. 1991, section 4.2, built from the same tangent-plane data the angle preserver
/// keeps (section 3.3): for every point M_i of the piece and every grid neighbour M_k of it inside the
/// piece, e_ik in R^2 is M_k projected onto the tangent plane at M_i and dilated about M_i back to the
/// chord length d(M_i, M_k) (steps 1-2 of the angle preserver), in an orthonormal frame (t1, n_i x t1)
/// of that plane. The e_ik of one point carry exactly its chord lengths and projected angles (the cross
/// angles theta1, theta2 and the geodesic-curvature angles theta3 of Figures 10-11). The energy is
///
///   E(P) = min over R_i in SO(2) of  sum_i sum_{k in N(i)} w_ik | (P_k - P_i) - R_i e_ik |^2,
///   w_ik = 1 / d(M_i, M_k)^2                                                   (dimensionless)
///
/// with N(i) the (up to four) grid neighbours of M_i in the piece: the sum of squared relative errors
/// of each neighbour against where the rigid frame of M_i places it, i.e. the angle-preserver
/// candidates of section 4.2 with one best-fitting rotation per point instead of one rotation per
/// reference neighbour. The relative weights make E independent of scale and weigh every grid edge
/// alike, as the relative edge-length error and Cr (eq. 1) do. E = 0 iff the piece is developed
/// exactly (a developable surface, up to the chord approximation). Zero-length chords (collapsed
/// rows) enter with e_ik = 0 and w_ik = 1 / (mean chord length)^2, pulling their points together.
///
/// Minimised by local/global alternation (as-rigid-as-possible): the local step fits each R_i in closed
/// form (the rotation of the 2x2 cross-covariance sum_k w_ik (P_k - P_i) e_ik^T); the global step
/// solves the sparse weighted Laplacian system of E for P with the R_i fixed and one point pinned, the
/// middle of the initial curve C_index. (index clamped to the rect): translation gauge, the fixed R_i
/// fix the rotation. The system is factored once with Eigen::SimplicialLDLT and re-solved each
/// iteration. Each step minimises E exactly in its own
/// variables, so E(P^n) never increases.
#include "core/flatten/grid/relax.h"

namespace unfurl {

/// E(P) above for the piece's current points.
double relax_energy(const SampledGrid& g, const GridPiece& piece);

/// Local/global minimisation of E from piece.P; stops when (E_(n-1) - E_n) <= opts.energy_tolerance *
/// E_n (converged), when E_n is below #edges * 1e-18, or after
/// opts.max_iterations (converged = false, note). RelaxResult::energy holds E of each iterate.
/// relax_piece calls this for RelaxOptions::Relaxation::Energy. If the system cannot be factored
/// (a piece whose grid graph falls apart), returns the input with converged = false and a note.
RelaxResult relax_piece_energy(const SampledGrid& g, const GridPiece& piece, const RelaxOptions& opts = {});

}  // namespace unfurl
