#include "core/curves/surface_projection.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/curves/cell_shell.h"
#include "core/error.h"

namespace unfurl {

namespace {

std::string shown_point(const Eigen::Vector3d& x) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "point (%g, %g, %g)", x(0), x(1), x(2));
  return buf;
}

// Closest point of triangle abc to p, with its barycentric coordinates (Ericson 2005, 5.1.5).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c, Eigen::Vector3d& bary) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return bary = {1, 0, 0}, a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bary = {0, 1, 0}, b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return bary = {1 - v, v, 0}, a + v * ab;
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return bary = {0, 0, 1}, c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return bary = {1 - w, 0, w}, a + w * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return bary = {0, 1 - w, w}, b + w * (c - b);
  }
  const double denom = va + vb + vc;
  if (!(std::abs(denom) > 0)) return bary = {1, 0, 0}, a;  // a degenerate triangle: its first corner
  const double v = vb / denom, w = vc / denom;
  return bary = {1 - v - w, v, w}, a + ab * v + ac * w;
}

}  // namespace

SurfacePoint snapped_surface_point(const TriMesh& mesh, int f, const Eigen::Vector3d& b0, double snap) {
  Eigen::Vector3d b = b0.cwiseMax(0.0);
  int zeros = 0;
  for (int k = 0; k < 3; ++k)
    if (b(k) <= snap) b(k) = 0, ++zeros;
  if (zeros >= 2) {
    int k = 0;
    b.maxCoeff(&k);
    return SurfacePoint::at_vertex(mesh.F(f, k));
  }
  b /= b.sum();
  if (zeros == 1) {
    int z = 0;
    b.minCoeff(&z);
    const int i = (z + 1) % 3, j = (z + 2) % 3;
    return SurfacePoint::on_edge(mesh.F(f, i), mesh.F(f, j), b(j));
  }
  return SurfacePoint::in_face(f, b);
}

SurfaceProjection project_to_surface(const TriangleGrid& grid, const Eigen::Vector3d& x, const ProjectionOptions& opts) {
  if (!x.allFinite()) throw InvalidInput(error_message("point", "non-finite coordinates"));
  const TriMesh& mesh = *grid.mesh;
  const Eigen::Vector3i c0 = grid.cell_of(x);
  // x clamped into the box: the distance from x to any point of a cell is at least the distance from
  // the clamped point (projection onto a convex set does not lengthen distances), so shells around c0
  // bound what is left.
  double best = INFINITY;
  int best_f = -1;
  Eigen::Vector3d best_b, b;
  const int rmax = grid.n.maxCoeff();
  for (int r = 0; r <= rmax; ++r) {
    for_each_shell_cell(c0, r, Eigen::Vector3i::Zero(), grid.n - Eigen::Vector3i::Ones(), [&](const Eigen::Vector3i& c) {
      const size_t cell = static_cast<size_t>(grid.index(c));
      for (int k = grid.start[cell]; k < grid.start[cell + 1]; ++k) {
        const int f = grid.faces[static_cast<size_t>(k)];
        const Eigen::Vector3d q = closest_on_triangle(x, mesh.V.row(mesh.F(f, 0)), mesh.V.row(mesh.F(f, 1)), mesh.V.row(mesh.F(f, 2)), b);
        const double d = (q - x).squaredNorm();
        if (d < best || (d == best && f < best_f)) best = d, best_f = f, best_b = b;
      }
    });
    if (best_f >= 0 && std::sqrt(best) <= r * grid.h) break;
  }
  const double dist = std::sqrt(best);
  if (!(dist <= opts.max_distance)) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%g mm from the surface, farther than %g mm", dist, opts.max_distance);
    throw InvalidInput(error_message(shown_point(x), buf));
  }
  SurfaceProjection out;
  out.point = snapped_surface_point(mesh, best_f, best_b, opts.snap);
  out.position = position(mesh, out.point);
  out.distance = dist;
  return out;
}

}  // namespace unfurl
