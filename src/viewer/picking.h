#pragma once
/// Picking an initial curve on the 3D view (Bennis et al. 1991, section 2.1: the user chooses
/// the isoparametric a piece grows around): the ray from the camera through the cursor, the grid
/// triangle it hits first, and the u or v isoparametric nearest to the hit. Pure geometry, no GL; rays
/// and triangles are GLM (glm::dvec3), grid points enter through render/glm_eigen.h.
#include <Eigen/Core>
#include <array>
#include <glm/vec3.hpp>
#include <optional>
#include <vector>

#include "core/flatten/grid/grid_piece.h"
#include "core/surface/sampled_grid.h"
#include "render/camera.h"

namespace unfurl::viewer {

/// A half-line origin + t dir, t >= 0; dir has unit length.
struct Ray {
  glm::dvec3 origin;
  glm::dvec3 dir;
};

/// The ray from the camera's eye through pixel (x, y) of a viewport width x height pixels (origin
/// at its top-left corner, y down, pixel centres at half-integers), with the camera's perspective.
Ray camera_ray(const render::OrbitCamera& camera, double x, double y, double width, double height);

/// Where a ray meets the grid: the distance along the ray and the fractional grid indices (i, j) of
/// the point (interpolated over the hit triangle).
struct GridHit {
  double t = 0;
  double i = 0, j = 0;
};

/// Ray-triangle distance (Moeller-Trumbore) with barycentric weights of b and c; nullopt when the
/// ray misses (either side of the triangle counts).
std::optional<std::array<double, 3>> intersect_triangle(const Ray& ray, const glm::dvec3& a, const glm::dvec3& b,
                                                        const glm::dvec3& c);

/// The nearest hit of `ray` on the triangles of triangulate_grid(g); nullopt when it misses.
std::optional<GridHit> pick_grid(const SampledGrid& g, const Ray& ray);

/// The isoparametric through the grid point nearest to the hit, of the family whose curve lies
/// closer: C_i. (family U, i = round(hit.i)) when |hit.i - round| <= |hit.j - round|, else C_.j.
/// The curve spans the whole grid (from 0, to -1).
InitialCurve nearest_isoparametric(const GridHit& hit, const SampledGrid& g);

/// The polyline of an isoparametric on g, as segments between consecutive grid points (mm),
/// zero-length ones (collapsed rows) left out, in the core's Eigen points that LineBuffers uploads.
/// Throws InvalidInput for an index outside g.
std::vector<std::array<Eigen::Vector3d, 2>> curve_segments(const SampledGrid& g, const InitialCurve& c);

}  // namespace unfurl::viewer
