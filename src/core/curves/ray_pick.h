#pragma once
/// Picking a point of a triangle mesh with a ray (the viewer's click, unprojected on its side): the
/// first triangle the ray meets, as a SurfacePoint, so drawn curves start anywhere on the surface and
/// not only at vertices (draw_surface_curve.h).
#include <Eigen/Core>
#include <optional>

#include "core/curves/surface_projection.h"
#include "core/curves/triangle_grid.h"

namespace unfurl {

/// Where a ray first meets the surface.
struct RayHit {
  SurfaceProjection hit;  ///< the point (its `distance` is 0)
  int face = -1;          ///< the triangle met
  double t = 0;           ///< ray parameter: hit.position = origin + t direction, t >= 0
};

/// The first intersection of the ray origin + t direction (t >= 0) with the triangles of grid.mesh
/// (Moeller & Trumbore 1997 per triangle, both sides count; the grid's cells walked in the ray's order,
/// Amanatides & Woo 1987), snapped like snapped_surface_point. Empty when the ray misses. Throws
/// InvalidInput for a non-finite origin or a zero or non-finite direction.
std::optional<RayHit> ray_pick(const TriangleGrid& grid, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                               double snap = 1e-6);

}  // namespace unfurl
