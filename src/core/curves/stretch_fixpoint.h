#pragma once
/// The coarse step of the curve smoothing (docs/curve_smoothing.md, "The coarse step"): a stretch of
/// consecutive edge points between two held points, moved at once to where step S1 of
/// smooth_surface_curve.h leaves every one of them where it is. The faces the stretch runs through
/// are unfolded into one plane (a strip of triangles, consecutive ones sharing the edge of the point
/// between them, as Polthier and Schmies 1998 unfold a geodesic's faces); there S1's target of point i
/// is where the chord p_{i-1} p_{i+1} crosses edge i, blended with ta_i by the balance, so the fixed
/// point of S1's Gauss-Seidel sweeps is
///   - for balance 0 the straight segment from the first to the last point of the unfolding, each
///     point where it crosses its edge (the shortest path through the strip: exact, no iteration);
///   - for balance beta > 0 the solution of the tridiagonal system
///       t_i = (1 - beta) [(1 - w_i) e_i.(x_{i-1} - a_i) + w_i e_i.(x_{i+1} - a_i)] / |e_i|^2 + beta ta_i,
///     x_j = a_j + t_j e_j the unfolded point on edge j (a_j its first end, e_j its direction) and w_i
///     the share of the chord on p_{i-1}'s side of edge i (w_i = d_{i-1} / (d_{i-1} + d_{i+1}), the
///     distances from the line of edge i), solved with the w_i held (Thomas' algorithm) and the w_i
///     updated from the solution until the parameters change by less than 1e-12 (at most 12 rounds).
/// The parameters are those of the points' own edges (SurfacePoint::t, from v0 to v1), not clamped to
/// [0, 1]: a value outside means the straight stretch would pass beyond an end of that edge (over a
/// vertex), which the caller decides about.
#include <optional>
#include <span>
#include <vector>

#include "core/curves/surface_curve.h"
#include "core/flatten/mesh/mesh_graph.h"

namespace unfurl {

/// The parameters t_1..t_m of the m = pts.size() - 2 inner points of `pts` (all edge points; the two
/// ends, of any kind, stay) at the fixed point of step S1 with balance `balance` in [0, 1) and the
/// inner points' parameters ta (m values) of the points of their edges nearest the initial curve
/// (used only when balance > 0). nullopt when the stretch does not unfold into a strip (consecutive
/// points share no face, an inner point's two segments lie in one face or a face not across its edge,
/// a neighbour on the line of an edge, or a non-finite or non-converging solution), or when the
/// straight segment does not cross the edges in order (the unfolded strip overlaps itself).
std::optional<std::vector<double>> stretch_fixpoint(const MeshGraph& g, std::span<const SurfacePoint> pts, double balance,
                                                    std::span<const double> ta);

}  // namespace unfurl
