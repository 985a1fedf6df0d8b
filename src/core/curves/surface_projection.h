#pragma once
/// Projection of 3D points near a triangle mesh onto it: the closest point on the surface as a
/// SurfacePoint (Lawonn 2014, section 3.2.4: a surface curve's points lie on the mesh), snapped to the
/// edge or vertex it lies on. Curves given as 3D points are projected with it before they are joined
/// (draw_surface_curve.h).
#include <Eigen/Core>

#include "core/curves/surface_curve.h"
#include "core/curves/triangle_grid.h"

namespace unfurl {

struct ProjectionOptions {
  /// Farthest a point may be from the surface, mm; a point farther away is refused (infinity: any).
  double max_distance = INFINITY;
  /// A barycentric coordinate at or below this (dimensionless) counts as 0: the point is snapped onto
  /// the edge or vertex opposite.
  double snap = 1e-6;
};

/// Where a point landed on the surface.
struct SurfaceProjection {
  SurfacePoint point;                                   ///< vertex, edge or face point
  Eigen::Vector3d position = Eigen::Vector3d::Zero();   ///< position(mesh, point), mm
  double distance = 0;                                  ///< from the given point to `position`, mm
};

/// The point of face f at barycentric coordinates b (each >= 0, summing to 1) as a SurfacePoint: a
/// vertex when two coordinates are <= snap, a point on the edge of the other two when one is (t from
/// the edge's first end, both ends in the face's order), else a face point. b is renormalised after
/// snapping.
SurfacePoint snapped_surface_point(const TriMesh& mesh, int f, const Eigen::Vector3d& b, double snap = 1e-6);

/// The closest point to x on the triangles of grid.mesh (Ericson 2005, section 5.1.5, per triangle;
/// the grid's cells visited in growing shells around x's cell until no nearer triangle can remain).
/// Ties go to the lower face index. Throws InvalidInput "point (x, y, z): ..." for a non-finite x or
/// one farther than opts.max_distance from the surface.
SurfaceProjection project_to_surface(const TriangleGrid& grid, const Eigen::Vector3d& x,
                                     const ProjectionOptions& opts = {});

}  // namespace unfurl
