#include "core/curves/curve_turning.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/curves/curve_local_geometry.h"

namespace unfurl {

namespace {

double planar(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  if (!(u.norm() > 0) || !(v.norm() > 0)) return NAN;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

}  // namespace

double turning_at(const MeshGraph& g, const SurfacePoint& a, const SurfacePoint& b, const SurfacePoint& c) {
  using namespace curve_geometry;
  const TriMesh& mesh = *g.mesh;
  const Eigen::Vector3d A = position(mesh, a), B = position(mesh, b), C = position(mesh, c);
  const int f1 = common_face(g, a, b), f2 = common_face(g, b, c);
  if (f1 < 0 || f2 < 0) return NAN;
  if (b.kind == SurfacePoint::Kind::Face || share_face(g, a, b, c)) return planar(B - A, C - B);
  if (b.kind == SurfacePoint::Kind::Edge) {
    const Eigen::Vector3d P0 = mesh.V.row(b.v0), P1 = mesh.V.row(b.v1);
    const double L = (P1 - P0).norm();
    if (!(L > 0)) return NAN;
    const Eigen::Vector3d e = (P1 - P0) / L;
    const auto unfold = [&](const Eigen::Vector3d& X, double side) {
      const double x = (X - P0).dot(e);
      return Eigen::Vector2d(x, side * (X - P0 - x * e).norm());
    };
    const Eigen::Vector2d a2 = unfold(A, -1), c2 = unfold(C, 1), b2(b.t * L, 0);
    const Eigen::Vector2d u = b2 - a2, v = c2 - b2;
    if (!(u.norm() > 0) || !(v.norm() > 0)) return NAN;
    return std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v));
  }
  const int w = b.v0;
  const VertexFan fan = vertex_fan(g, w);
  std::vector<int> fa, fc;
  faces_of(g, a, fa);
  faces_of(g, c, fc);
  const double pa = fan_position(mesh, w, fan, A, fa), pc = fan_position(mesh, w, fan, C, fc);
  if (std::isnan(pa) || std::isnan(pc)) return planar(B - A, C - B);
  const double alpha = std::min(wedge_angle(fan, pa, pc, true), wedge_angle(fan, pa, pc, false));
  return std::max(0.0, M_PI - alpha);
}

double bending_at(const MeshGraph& g, const SurfacePoint& a, const SurfacePoint& b, const SurfacePoint& c) {
  const double t = turning_at(g, a, b, c);
  if (std::isnan(t) || t == 0) return 0;
  const Eigen::Vector3d B = position(*g.mesh, b);
  const double l = 0.5 * ((B - position(*g.mesh, a)).norm() + (position(*g.mesh, c) - B).norm());
  return l > 0 ? t * t / l : 0.0;
}

CurveTurning surface_curve_turning(const MeshGraph& g, const SurfaceCurve& curve) {
  const TriMesh& mesh = *g.mesh;
  CurveTurning out;
  const int n = static_cast<int>(curve.points.size());
  out.turning = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) {
    const bool end = !curve.closed && (i == 0 || i == n - 1);
    if (i + 1 < n || curve.closed)
      out.length += (position(mesh, curve.points[static_cast<size_t>((i + 1) % n)]) - position(mesh, curve.points[static_cast<size_t>(i)])).norm();
    if (end || n < 3) continue;
    const double t = turning_at(g, curve.points[static_cast<size_t>((i + n - 1) % n)], curve.points[static_cast<size_t>(i)],
                                curve.points[static_cast<size_t>((i + 1) % n)]);
    out.turning(i) = std::isnan(t) ? 0.0 : t;
    if (out.turning(i) > 0) {  // bending_at's term, from the turning just found
      const Eigen::Vector3d B = position(mesh, curve.points[static_cast<size_t>(i)]);
      const double l = 0.5 * ((B - position(mesh, curve.points[static_cast<size_t>((i + n - 1) % n)])).norm() +
                              (position(mesh, curve.points[static_cast<size_t>((i + 1) % n)]) - B).norm());
      if (l > 0) out.bending += t * t / l;
    }
  }
  out.total = out.turning.sum();
  out.mean_abs_kg = out.length > 0 ? out.total / out.length : 0.0;
  return out;
}

}  // namespace unfurl
