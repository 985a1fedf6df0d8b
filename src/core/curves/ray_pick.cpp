#include "core/curves/ray_pick.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace unfurl {

namespace {

// Moeller-Trumbore: the ray parameter and barycentric coordinates of the hit, or false.
bool ray_triangle(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                  const Eigen::Vector3d& c, double& t, Eigen::Vector3d& bary) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a, p = d.cross(e2);
  const double det = e1.dot(p);
  if (!(std::abs(det) > 1e-300)) return false;
  const double inv = 1 / det;
  const Eigen::Vector3d s = o - a;
  const double u = s.dot(p) * inv;
  if (u < 0 || u > 1) return false;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = d.dot(q) * inv;
  if (v < 0 || u + v > 1) return false;
  t = e2.dot(q) * inv;
  if (t < 0) return false;
  bary = {1 - u - v, u, v};
  return true;
}

}  // namespace

std::optional<RayHit> ray_pick(const TriangleGrid& grid, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                               double snap) {
  if (!origin.allFinite()) throw InvalidInput(error_message("ray", "non-finite origin"));
  if (!direction.allFinite() || !(direction.norm() > 0)) throw InvalidInput(error_message("ray", "zero or non-finite direction"));
  const TriMesh& mesh = *grid.mesh;
  const Eigen::Vector3d hi = grid.lo + grid.h * grid.n.cast<double>();
  // Clip the ray to the grid's box (slabs).
  double t0 = 0, t1 = INFINITY;
  for (int k = 0; k < 3; ++k) {
    if (direction(k) == 0) {
      if (origin(k) < grid.lo(k) || origin(k) > hi(k)) return std::nullopt;
      continue;
    }
    double a = (grid.lo(k) - origin(k)) / direction(k), b = (hi(k) - origin(k)) / direction(k);
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  if (t0 > t1) return std::nullopt;
  Eigen::Vector3i c = grid.cell_of(origin + t0 * direction);
  Eigen::Vector3i step;
  Eigen::Vector3d next, delta;
  for (int k = 0; k < 3; ++k) {
    if (direction(k) > 0) {
      step(k) = 1;
      next(k) = (grid.lo(k) + (c(k) + 1) * grid.h - origin(k)) / direction(k);
      delta(k) = grid.h / direction(k);
    } else if (direction(k) < 0) {
      step(k) = -1;
      next(k) = (grid.lo(k) + c(k) * grid.h - origin(k)) / direction(k);
      delta(k) = -grid.h / direction(k);
    } else {
      step(k) = 0;
      next(k) = INFINITY;
      delta(k) = INFINITY;
    }
  }
  double best_t = INFINITY;
  int best_f = -1;
  Eigen::Vector3d best_b, bary;
  for (;;) {
    const size_t cell = static_cast<size_t>(grid.index(c));
    for (int k = grid.start[cell]; k < grid.start[cell + 1]; ++k) {
      const int f = grid.faces[static_cast<size_t>(k)];
      double t = 0;
      if (ray_triangle(origin, direction, mesh.V.row(mesh.F(f, 0)), mesh.V.row(mesh.F(f, 1)), mesh.V.row(mesh.F(f, 2)), t, bary) &&
          (t < best_t || (t == best_t && f < best_f)))
        best_t = t, best_f = f, best_b = bary;
    }
    int axis = 0;
    next.minCoeff(&axis);
    const double exit_t = next(axis);
    if (best_f >= 0 && best_t <= exit_t) break;
    if (exit_t > t1) break;
    c(axis) += step(axis);
    if (c(axis) < 0 || c(axis) >= grid.n(axis)) break;
    next(axis) += delta(axis);
  }
  if (best_f < 0) return std::nullopt;
  RayHit h;
  h.face = best_f;
  h.t = best_t;
  h.hit.point = snapped_surface_point(mesh, best_f, best_b, snap);
  h.hit.position = position(mesh, h.hit.point);
  h.hit.distance = 0;
  return h;
}

}  // namespace unfurl
