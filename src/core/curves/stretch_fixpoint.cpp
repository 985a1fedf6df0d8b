#include "core/curves/stretch_fixpoint.h"

#include <cmath>

#include "core/curves/curve_local_geometry.h"
#include "core/geometry/cross2.h"

namespace unfurl {

namespace {

using curve_geometry::common_face;
using curve_geometry::holds;

// One face of the strip laid in the plane: its corners and their unfolded positions.
struct PlacedFace {
  int f = -1;
  int v[3] = {-1, -1, -1};
  Eigen::Vector2d x[3];
  const Eigen::Vector2d* at(int w) const {
    for (int k = 0; k < 3; ++k)
      if (v[k] == w) return &x[k];
    return nullptr;
  }
};

PlacedFace place_first(const TriMesh& mesh, int f) {
  PlacedFace p;
  p.f = f;
  for (int k = 0; k < 3; ++k) p.v[k] = mesh.F(f, k);
  const Eigen::Vector3d A = mesh.V.row(p.v[0]), B = mesh.V.row(p.v[1]), C = mesh.V.row(p.v[2]);
  const double L = (B - A).norm();
  const Eigen::Vector3d e = (B - A) / L;
  const double along = (C - A).dot(e);
  p.x[0] = Eigen::Vector2d::Zero();
  p.x[1] = Eigen::Vector2d(L, 0);
  p.x[2] = Eigen::Vector2d(along, (C - A - along * e).norm());
  return p;
}

// Face f, across edge a-b from `prev`, laid on the other side of the line of a-b.
bool place_across(const TriMesh& mesh, const PlacedFace& prev, int f, int a, int b, PlacedFace& out) {
  const Eigen::Vector2d *pa = prev.at(a), *pb = prev.at(b);
  int c_prev = -1, w = -1;
  for (int k = 0; k < 3; ++k) {
    if (prev.v[k] != a && prev.v[k] != b) c_prev = k;
    const int u = mesh.F(f, k);
    if (u != a && u != b) w = u;
  }
  if (!pa || !pb || c_prev < 0 || w < 0) return false;
  const Eigen::Vector3d A = mesh.V.row(a), B = mesh.V.row(b), W = mesh.V.row(w);
  const double L = (B - A).norm();
  if (!(L > 0)) return false;
  const Eigen::Vector3d e = (B - A) / L;
  const double along = (W - A).dot(e), across = (W - A - along * e).norm();
  const Eigen::Vector2d d = (*pb - *pa).normalized();
  Eigen::Vector2d n(-d.y(), d.x());
  if (cross2(d, prev.x[c_prev] - *pa) > 0) n = -n;
  out.f = f;
  out.v[0] = a, out.v[1] = b, out.v[2] = w;
  out.x[0] = *pa, out.x[1] = *pb, out.x[2] = *pa + along * d + across * n;
  return true;
}

// The unfolded position of p in the placed face (p lies in it).
Eigen::Vector2d unfolded(const TriMesh& mesh, const PlacedFace& pf, const SurfacePoint& p) {
  switch (p.kind) {
    case SurfacePoint::Kind::Vertex: return *pf.at(p.v0);
    case SurfacePoint::Kind::Edge: return (1 - p.t) * *pf.at(p.v0) + p.t * *pf.at(p.v1);
    case SurfacePoint::Kind::Face: {
      Eigen::Vector2d x = Eigen::Vector2d::Zero();
      for (int k = 0; k < 3; ++k) x += p.bary(k) * *pf.at(mesh.F(p.face, k));
      return x;
    }
  }
  return Eigen::Vector2d::Zero();
}

// Solves the tridiagonal system lo_i x_{i-1} + x_i + up_i x_{i+1} = r_i (Thomas); false when a pivot
// vanishes.
bool solve_tridiagonal(std::vector<double>& lo, std::vector<double>& up, std::vector<double>& r) {
  const size_t m = r.size();
  double piv = 1;
  for (size_t i = 0; i < m; ++i) {
    piv = 1 - (i > 0 ? lo[i] * up[i - 1] : 0.0);
    if (!(std::abs(piv) > 1e-14)) return false;
    up[i] /= piv;
    r[i] = (r[i] - (i > 0 ? lo[i] * r[i - 1] : 0.0)) / piv;
  }
  for (size_t i = m - 1; i-- > 0;) r[i] -= up[i] * r[i + 1];
  return true;
}

}  // namespace

std::optional<std::vector<double>> stretch_fixpoint(const MeshGraph& g, std::span<const SurfacePoint> pts, double balance,
                                                    std::span<const double> ta) {
  const TriMesh& mesh = *g.mesh;
  if (pts.size() < 3) return std::nullopt;
  const size_t m = pts.size() - 2;
  if (balance > 0 && ta.size() != m) return std::nullopt;
  // Unfold the strip: face k holds points k and k + 1; face k + 1 lies across point k + 1's edge.
  std::vector<Eigen::Vector2d> A(m), E(m);
  const int f0 = common_face(g, pts[0], pts[1]);
  if (f0 < 0) return std::nullopt;
  PlacedFace cur = place_first(mesh, f0);
  const Eigen::Vector2d X0 = unfolded(mesh, cur, pts[0]);
  for (size_t i = 1; i <= m; ++i) {
    const SurfacePoint& p = pts[i];
    if (p.kind != SurfacePoint::Kind::Edge || !holds(mesh, cur.f, p)) return std::nullopt;
    const int fa = g.face(p.v0, p.v1), fb = g.face(p.v1, p.v0);
    const int next = fa == cur.f ? fb : fb == cur.f ? fa : -1;
    if (next < 0 || !holds(mesh, next, pts[i + 1])) return std::nullopt;
    PlacedFace nf;
    if (!place_across(mesh, cur, next, p.v0, p.v1, nf)) return std::nullopt;
    A[i - 1] = *nf.at(p.v0);
    E[i - 1] = *nf.at(p.v1) - A[i - 1];
    cur = nf;
  }
  const Eigen::Vector2d X1 = unfolded(mesh, cur, pts[m + 1]);
  std::vector<double> t(m);
  if (!(balance > 0)) {
    // The straight segment X0 -> X1: X0 + s D = A_i + t_i E_i.
    const Eigen::Vector2d D = X1 - X0;
    double s_last = 0;
    for (size_t i = 0; i < m; ++i) {
      const double den = cross2(E[i], D);
      if (!(std::abs(den) > 1e-14 * E[i].squaredNorm() + 1e-300)) return std::nullopt;
      t[i] = cross2(X0 - A[i], D) / den;
      const double s = cross2(A[i] - X0, E[i]) / -den;
      if (!std::isfinite(t[i]) || !std::isfinite(s)) return std::nullopt;
      // Where the segment passes beyond the edge the caller splits the stretch; within, it must
      // cross the edges in order.
      if (t[i] < 0 || t[i] > 1) continue;
      if (!(s > s_last) || !(s < 1)) return std::nullopt;
      s_last = s;
    }
    return t;
  }
  for (size_t i = 0; i < m; ++i) t[i] = pts[i + 1].t;
  std::vector<double> lo(m), up(m), r(m);
  const auto x = [&](long j) {  // the unfolded point j of the stretch (0 and m + 1: the ends)
    return j == 0 ? X0 : j == static_cast<long>(m) + 1 ? X1 : Eigen::Vector2d(A[j - 1] + t[j - 1] * E[j - 1]);
  };
  for (int round = 0; round < 20; ++round) {
    for (size_t i = 0; i < m; ++i) {
      const long j = static_cast<long>(i) + 1;
      const Eigen::Vector2d xa = x(j - 1), xc = x(j + 1);
      const double sa = cross2(E[i], xa - A[i]), sc = cross2(E[i], xc - A[i]);
      if (!(sa * sc < 0)) return std::nullopt;
      const double w = sa / (sa - sc), e2 = E[i].squaredNorm();
      const Eigen::Vector2d Qa = i > 0 ? A[i - 1] : X0, Qc = i + 1 < m ? A[i + 1] : X1;
      lo[i] = i > 0 ? -(1 - balance) * (1 - w) * E[i].dot(E[i - 1]) / e2 : 0.0;
      up[i] = i + 1 < m ? -(1 - balance) * w * E[i].dot(E[i + 1]) / e2 : 0.0;
      r[i] = balance * ta[i] + (1 - balance) * ((1 - w) * E[i].dot(Qa - A[i]) + w * E[i].dot(Qc - A[i])) / e2;
    }
    if (!solve_tridiagonal(lo, up, r)) return std::nullopt;
    double change = 0;
    for (size_t i = 0; i < m; ++i) {
      if (!std::isfinite(r[i])) return std::nullopt;
      change = std::max(change, std::abs(r[i] - t[i]));
    }
    t.swap(r);
    if (change < 1e-12) return t;
  }
  return std::nullopt;
}

}  // namespace unfurl
