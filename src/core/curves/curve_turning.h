#pragma once
/// The geodesic curvature of a surface curve measured on the mesh itself (intrinsically): the turning
/// angle at each point in the unfolding of the faces around it. This is the quantity the smoothing of
/// Lawonn 2014 (section 3.2) lowers; smooth_surface_curve.h reports it before and after.
#include <Eigen/Core>

#include "core/curves/surface_curve.h"
#include "core/flatten/mesh/mesh_graph.h"

namespace unfurl {

/// The turning of a curve, point by point and in total.
struct CurveTurning {
  Eigen::VectorXd turning;  ///< #points unsigned turning angle, radians; 0 at the two ends of an open curve
  double total = 0;         ///< sum of `turning`, radians
  double length = 0;        ///< the curve's length, mm
  double mean_abs_kg = 0;   ///< total / length: the mean |k_g|, 1/mm (0 for a zero length)
  /// The bending energy sum_i turning_i^2 / l_i, l_i the mean length of the two segments at point i:
  /// the discrete integral of k_g^2 ds (k_g = turning_i / l_i), 1/mm. Unlike the total turning it
  /// falls when a bend is spread over more points, so Laplacian smoothing lowers it.
  double bending = 0;
};

/// The unsigned turning angle (radians, in [0, pi]) at point b between its neighbours a and c on the
/// mesh of g (a and b, b and c each sharing a face):
/// - b on edge e: the angle between a->b and b->c with the two faces of e unfolded into one plane
///   about e (Polthier & Schmies 1998, straightest geodesics; exact for the intrinsic geometry);
/// - b at vertex w: max(0, pi - alpha), alpha the smaller of the two angles about w between the
///   directions to a and to c, each summed over the faces of w's fan on its side (only the interior side
///   at a boundary vertex). 0 when both sides are >= pi: such a curve cannot be shortened at w;
/// - b inside a face, or a, b, c in one face: the planar angle.
/// NaN when a or c shares no face with b or coincides with it.
double turning_at(const MeshGraph& g, const SurfacePoint& a, const SurfacePoint& b, const SurfacePoint& c);

/// turning_at(a, b, c)^2 / ((|b - a| + |c - b|) / 2): point b's term of the bending energy, 1/mm (0 where
/// turning_at is NaN).
double bending_at(const MeshGraph& g, const SurfacePoint& a, const SurfacePoint& b, const SurfacePoint& c);

/// turning_at at every point of `curve` (the ends of an open curve count 0), with the length, the
/// mean |k_g| and the bending energy. The curve must pass check_surface_curves.
CurveTurning surface_curve_turning(const MeshGraph& g, const SurfaceCurve& curve);

}  // namespace unfurl
