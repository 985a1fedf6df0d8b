#pragma once
/// Geodesic curvature of a polyline lying on a surface: the discrete turning angle of the polyline
/// in the surface's tangent plane at each of its points, over the mean length of the two chords
/// there (the Lemma of Bennis et al. 1991, section 3.1: a curve with k_g = 0 is a geodesic
/// and develops into a straight line). Used to choose initial curves; this is the extrinsic
/// measure (chords projected on normals). Curves drawn on meshes are measured intrinsically, in the
/// unfolding of the faces they cross, by curves/curve_turning.h.
#include <Eigen/Core>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

struct PolylineCurvature {
  /// #P signed geodesic curvature, 1/mm: positive where the curve turns left about the normal
  /// (counter-clockwise seen from its tip). NaN at the two ends of an open polyline and where a
  /// chord has zero length.
  Eigen::VectorXd kg;
  /// #P signed turning angle in the tangent plane, radians (NaN where kg is).
  Eigen::VectorXd turning;
  double mean_abs_kg = 0;  ///< mean |k_g| over the points where it is defined (0 if none)
  /// Sum of the turning angles. For a simple closed curve bounding a disc D this approaches
  /// 2 pi - integral of K over D (Gauss-Bonnet), e.g. 2 pi cos(theta) for a sphere's circle of
  /// polar angle theta.
  double total_turning = 0;
};

/// k_g at every point of the polyline `points` (#P x 3, mm) with the surface's normals there
/// (#P x 3, any non-zero length). At point b between a and c, the chords b - a and c - b are
/// projected onto the plane normal to n_b and k_g = atan2((t1 x t2) . n, t1 . t2) / ((|b-a| + |c-b|) / 2).
/// `closed` joins the last point to the first. Throws InvalidInput for fewer than 3 points, sizes
/// that differ, non-finite values or a zero normal.
PolylineCurvature polyline_geodesic_curvature(const MatrixX3d& points, const MatrixX3d& normals, bool closed);

}  // namespace unfurl
