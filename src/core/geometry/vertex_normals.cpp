#include "core/geometry/vertex_normals.h"

#include <Eigen/Geometry>
#include <string>

#include "core/error.h"
#include "core/geometry/mesh_checks.h"

namespace unfurl {

namespace {

// What face f adds to the normal of its corner k.
Eigen::Vector3d corner_weight(const TriMesh& mesh, int f, int k, NormalWeighting weighting) {
  if (weighting == NormalWeighting::area) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    return (b - a).cross(c - a);
  }
  const Eigen::Vector3d p = mesh.V.row(mesh.F(f, k));
  const Eigen::Vector3d e1 = mesh.V.row(mesh.F(f, (k + 1) % 3)).transpose() - p;
  const Eigen::Vector3d e2 = mesh.V.row(mesh.F(f, (k + 2) % 3)).transpose() - p;
  return e1.cross(e2) / (e1.squaredNorm() * e2.squaredNorm());
}

void check_area_mesh(const TriMesh& mesh) {
  const int nv = mesh.num_vertices();
  if (!mesh.V.allFinite()) throw InvalidInput(error_message("vertex_normals", "vertex coordinates are not finite"));
  for (int f = 0; f < mesh.num_faces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int i = mesh.F(f, k);
      if (i < 0 || i >= nv)
        throw InvalidInput(error_message("vertex_normals", "face " + std::to_string(f) + " has vertex index " +
                                                               std::to_string(i) + " outside [0, " +
                                                               std::to_string(nv) + ")"));
    }
  }
}

}  // namespace

MatrixX3d vertex_normals(const TriMesh& mesh, const VertexNormalsOptions& opts) {
  if (opts.weighting == NormalWeighting::max) {
    geometry_detail::check_triangle_mesh(mesh, "vertex_normals");
  } else {
    check_area_mesh(mesh);
  }
  MatrixX3d N = MatrixX3d::Zero(mesh.num_vertices(), 3);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    if (opts.weighting == NormalWeighting::area) {
      const Eigen::RowVector3d w = corner_weight(mesh, f, 0, opts.weighting).transpose();  // the same at each corner
      for (int k = 0; k < 3; ++k) N.row(mesh.F(f, k)) += w;
    } else {
      for (int k = 0; k < 3; ++k) N.row(mesh.F(f, k)) += corner_weight(mesh, f, k, opts.weighting).transpose();
    }
  }
  for (int i = 0; i < N.rows(); ++i) {
    const double len = N.row(i).norm();
    if (len > 0) {
      N.row(i) /= len;
    } else {
      N.row(i) = opts.fallback.transpose();
    }
  }
  return N;
}

Eigen::Vector3d vertex_normal(const TriMesh& mesh, int v, std::span<const int> faces,
                              const VertexNormalsOptions& opts) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (const int f : faces) {
    for (int k = 0; k < 3; ++k) {
      if (mesh.F(f, k) == v) n += corner_weight(mesh, f, k, opts.weighting);
    }
  }
  const double len = n.norm();
  return len > 0 ? Eigen::Vector3d(n / len) : opts.fallback;
}

}  // namespace unfurl
