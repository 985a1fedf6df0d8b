#include "core/geometry/shape_operator.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>

#include "core/error.h"
#include "core/geometry/frame_rotation.h"
#include "core/geometry/mesh_checks.h"
#include "core/geometry/vertex_normals.h"
#include "core/geometry/voronoi_area.h"

namespace unfurl {
namespace {

using Eigen::Matrix2d;
using Eigen::Vector2d;
using Eigen::Vector3d;

// Turns the frame (u, v) of normal `from` onto the plane of normal `to` (eq. 11).
void rotate_frame(const Vector3d& from, const Vector3d& to, Vector3d& u, Vector3d& v) {
  u = geometry_detail::rotate_between_normals(from, to, u);
  v = geometry_detail::rotate_between_normals(from, to, v);
}

// Any unit vector orthogonal to the unit vector n.
Vector3d orthogonal_unit(const Vector3d& n) {
  const Vector3d axis = std::abs(n.x()) < 0.6 ? Vector3d::UnitX() : Vector3d::UnitY();
  return (axis - axis.dot(n) * n).normalized();
}

// Fully symmetric 2x2x2 tensor with entries a = T_xxx, b = T_xxy, c = T_xyy, d = T_yyy, evaluated at
// (p, q, r).
double eval3(const Eigen::Vector4d& t, const Vector2d& p, const Vector2d& q, const Vector2d& r) {
  double s = 0;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) s += t[i + j + k] * p[i] * q[j] * r[k];
  return s;
}

MatrixX3d checked_normals(const TriMesh& mesh, const MatrixX3d& given) {
  if (given.rows() == 0) return vertex_normals(mesh);
  if (given.rows() != mesh.num_vertices())
    throw InvalidInput(error_message("shape_operator", "options.normals needs one row per vertex"));
  MatrixX3d n = given;
  for (int i = 0; i < n.rows(); ++i) {
    const double len = n.row(i).norm();
    if (!std::isfinite(len) || len == 0)
      throw InvalidInput(error_message("shape_operator", "normal " + std::to_string(i) + " is zero or not finite"));
    n.row(i) /= len;
  }
  return n;
}

}  // namespace

ShapeOperatorResult shape_operator(const TriMesh& mesh, const ShapeOperatorOptions& options) {
  geometry_detail::check_triangle_mesh(mesh, "shape_operator");
  const int nv = mesh.num_vertices(), nf = mesh.num_faces();
  ShapeOperatorResult r;
  r.normal = checked_normals(mesh, options.normals);
  r.boundary = geometry_detail::boundary_vertex_mask(mesh);
  const MatrixX3d& N = r.normal;
  const MatrixX3d corner_area = mixed_voronoi_areas(mesh).corner;

  // Vertex frames (up, vp) orthogonal to the normals; accumulators for S in them.
  MatrixX3d up(nv, 3), vp(nv, 3);
  for (int i = 0; i < nv; ++i) {
    const Vector3d n = N.row(i);
    const Vector3d a = orthogonal_unit(n);
    up.row(i) = a;
    vp.row(i) = n.cross(a);
  }
  Eigen::VectorXd weight = Eigen::VectorXd::Zero(nv);
  MatrixX3d S = MatrixX3d::Zero(nv, 3);  // (S_uu, S_uv, S_vv) per vertex

  std::vector<Vector3d> fx(static_cast<size_t>(nf)), fy(static_cast<size_t>(nf)), fn(static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f) {
    Vector3d p[3], n[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = mesh.V.row(mesh.F(f, k));
      n[k] = N.row(mesh.F(f, k));
    }
    const Vector3d nface = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
    const Vector3d x = (p[1] - p[0]).normalized();  // eq. 9
    const Vector3d y = nface.cross(x);
    fx[static_cast<size_t>(f)] = x;
    fy[static_cast<size_t>(f)] = y;
    fn[static_cast<size_t>(f)] = nface;
    // Eq. 10, normal equations for (S_xx, S_xy, S_yy).
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Vector3d b = Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const Vector3d e = p[(k + 2) % 3] - p[(k + 1) % 3];
      const Vector3d dn = n[(k + 2) % 3] - n[(k + 1) % 3];
      const double ex = e.dot(x), ey = e.dot(y), nx = -dn.dot(x), ny = -dn.dot(y);
      A(0, 0) += ex * ex;
      A(0, 1) += ex * ey;
      A(1, 1) += ex * ex + ey * ey;
      A(1, 2) += ex * ey;
      A(2, 2) += ey * ey;
      b += Vector3d(ex * nx, ey * nx + ex * ny, ey * ny);
    }
    A(1, 0) = A(0, 1);
    A(2, 1) = A(1, 2);
    const Vector3d s = A.ldlt().solve(b);
    Matrix2d Sf;
    Sf << s[0], s[1], s[1], s[2];
    for (int k = 0; k < 3; ++k) {
      const int i = mesh.F(f, k);
      Vector3d u = up.row(i), v = vp.row(i);
      rotate_frame(N.row(i), nface, u, v);
      const Vector2d a(u.dot(x), u.dot(y)), c(v.dot(x), v.dot(y));
      const double w = corner_area(f, k);
      S.row(i) += w * Eigen::RowVector3d(a.dot(Sf * a), a.dot(Sf * c), c.dot(Sf * c));
      weight[i] += w;
    }
  }

  r.k1.resize(nv);
  r.k2.resize(nv);
  r.d1.resize(nv, 3);
  r.d2.resize(nv, 3);
  for (int i = 0; i < nv; ++i) {
    if (weight[i] <= 0) {
      r.k1[i] = r.k2[i] = 0;
      r.d1.row(i) = up.row(i);
      r.d2.row(i) = vp.row(i);
      continue;
    }
    Matrix2d Si;
    Si << S(i, 0), S(i, 1), S(i, 1), S(i, 2);
    Si /= weight[i];
    const Eigen::SelfAdjointEigenSolver<Matrix2d> es(Si);  // ascending eigenvalues
    r.k1[i] = es.eigenvalues()[1];
    r.k2[i] = es.eigenvalues()[0];
    const Vector2d e1 = es.eigenvectors().col(1);
    const Vector3d d1 = e1[0] * up.row(i).transpose() + e1[1] * vp.row(i).transpose();
    r.d1.row(i) = d1.normalized();
    r.d2.row(i) = N.row(i).cross(r.d1.row(i)).normalized();
  }
  if (!options.derivative) return r;

  // Equation 12: fit C per face to the change of the vertex shape operators along the edges.
  r.dcurv = MatrixX4d::Zero(nv, 4);
  for (int f = 0; f < nf; ++f) {
    const Vector3d x = fx[static_cast<size_t>(f)], y = fy[static_cast<size_t>(f)], nface = fn[static_cast<size_t>(f)];
    Vector3d p[3];
    Eigen::Vector3d sf[3];  // vertex shape operators in the face frame (S_xx, S_xy, S_yy)
    Vector2d a1[3], a2[3];  // the vertex principal frames turned onto the face, in (x, y)
    for (int k = 0; k < 3; ++k) {
      const int i = mesh.F(f, k);
      p[k] = mesh.V.row(i);
      Vector3d u = r.d1.row(i), v = r.d2.row(i);
      rotate_frame(N.row(i), nface, u, v);
      a1[k] = Vector2d(u.dot(x), u.dot(y));
      a2[k] = Vector2d(v.dot(x), v.dot(y));
      const Matrix2d Sk = r.k1[i] * a1[k] * a1[k].transpose() + r.k2[i] * a2[k] * a2[k].transpose();
      sf[k] = Vector3d(Sk(0, 0), Sk(0, 1), Sk(1, 1));
    }
    Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
    Eigen::Vector4d b = Eigen::Vector4d::Zero();
    for (int k = 0; k < 3; ++k) {
      const Vector3d e = p[(k + 2) % 3] - p[(k + 1) % 3];
      const Vector3d ds = sf[(k + 2) % 3] - sf[(k + 1) % 3];
      const double ex = e.dot(x), ey = e.dot(y);
      // ds_m = ex * C_(m) + ey * C_(m+1) for m = 0, 1, 2.
      for (int m = 0; m < 3; ++m) {
        Eigen::Vector4d row = Eigen::Vector4d::Zero();
        row[m] = ex;
        row[m + 1] = ey;
        A += row * row.transpose();
        b += row * ds[m];
      }
    }
    const Eigen::Vector4d C = A.ldlt().solve(b);
    for (int k = 0; k < 3; ++k) {
      const int i = mesh.F(f, k);
      const double w = corner_area(f, k);
      const Vector2d& q1 = a1[k];
      const Vector2d& q2 = a2[k];
      r.dcurv.row(i) += w * Eigen::RowVector4d(eval3(C, q1, q1, q1), eval3(C, q1, q1, q2), eval3(C, q1, q2, q2),
                                               eval3(C, q2, q2, q2));
    }
  }
  for (int i = 0; i < nv; ++i)
    if (weight[i] > 0) r.dcurv.row(i) /= weight[i];
  return r;
}

}  // namespace unfurl
