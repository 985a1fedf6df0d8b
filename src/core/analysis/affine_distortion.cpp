#include "core/analysis/affine_distortion.h"

#include <Eigen/Geometry>
#include <cmath>

#include "core/error.h"

namespace unfurl {

Svd2 svd2(const Eigen::Matrix2d& f) {
  const double E = 0.5 * (f(0, 0) + f(1, 1)), F = 0.5 * (f(0, 0) - f(1, 1));
  const double G = 0.5 * (f(1, 0) + f(0, 1)), H = 0.5 * (f(1, 0) - f(0, 1));
  const double Q = std::hypot(E, H), R = std::hypot(F, G);
  const double a1 = std::atan2(G, F), a2 = std::atan2(H, E);
  return {Q + R, Q - R, 0.5 * (a2 + a1)};
}

bool triangle_affine_map(const Eigen::Vector3d& A, const Eigen::Vector3d& B, const Eigen::Vector3d& C,
                         const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                         Eigen::Matrix2d& f) {
  const Eigen::Vector3d e1 = B - A, e2 = C - A;
  const double Bx = e1.norm();
  if (!(Bx > 0)) return false;
  const Eigen::Vector3d Q1 = e1 / Bx;
  const double Cx = e2.dot(Q1);
  const double Cy = (e2 - Cx * Q1).norm();  // eq. 21 / 23
  if (!(Cy > 1e-14 * Bx)) return false;
  Eigen::Matrix2d S, T;
  S << Bx, Cx, 0, Cy;
  T.col(0) = b - a;
  T.col(1) = c - a;
  // f = T S^-1 with S upper triangular (eq. 25).
  Eigen::Matrix2d Sinv;
  Sinv << 1 / Bx, -Cx / (Bx * Cy), 0, 1 / Cy;
  f = T * Sinv;
  return true;
}

AffineDistortion affine_distortion(const TriMesh& m, double uv_scale) {
  if (!m.has_uv()) throw InvalidInput(error_message("affine_distortion", "mesh has no texture coordinates"));
  const Eigen::Index nf = m.F.rows();
  AffineDistortion d;
  d.dp.resize(nf);
  d.dq.resize(nf);
  d.phi.resize(nf);
  d.det.resize(nf);
  d.area3d.resize(nf);
  d.flag.resize(nf);
  const int nv = m.num_vertices(), nuv = static_cast<int>(m.UV.rows());
  for (Eigen::Index t = 0; t < nf; ++t) {
    for (int k = 0; k < 3; ++k) {
      if (m.F(t, k) < 0 || m.F(t, k) >= nv || m.FUV(t, k) < 0 || m.FUV(t, k) >= nuv)
        throw InvalidInput(error_message("affine_distortion", "face " + std::to_string(t) + " has an index out of range"));
    }
    const Eigen::Vector3d A = m.V.row(m.F(t, 0)), B = m.V.row(m.F(t, 1)), C = m.V.row(m.F(t, 2));
    const Eigen::Vector2d a = uv_scale * m.UV.row(m.FUV(t, 0)).transpose();
    const Eigen::Vector2d b = uv_scale * m.UV.row(m.FUV(t, 1)).transpose();
    const Eigen::Vector2d c = uv_scale * m.UV.row(m.FUV(t, 2)).transpose();
    d.area3d[t] = 0.5 * (B - A).cross(C - A).norm();
    Eigen::Matrix2d f;
    if (!triangle_affine_map(A, B, C, a, b, c, f) || !f.allFinite()) {
      d.dp[t] = d.dq[t] = d.phi[t] = d.det[t] = 0;
      d.flag[t] = 2;
      continue;
    }
    const Svd2 s = svd2(f);
    d.dp[t] = s.s1;
    d.dq[t] = std::abs(s.s2);
    d.phi[t] = s.phi;
    d.det[t] = s.s1 * s.s2;
    d.flag[t] = d.dq[t] <= 1e-12 * d.dp[t] ? 2 : (s.s2 < 0 ? 1 : 0);
  }
  return d;
}

}  // namespace unfurl
