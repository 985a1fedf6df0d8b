#include "core/curves/curve_local_geometry.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace unfurl::curve_geometry {

namespace {

int third(const TriMesh& mesh, int f, int a, int b) {
  for (int k = 0; k < 3; ++k) {
    const int v = mesh.F(f, k);
    if (v != a && v != b) return v;
  }
  return -1;
}

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

VertexFan vertex_fan(const MeshGraph& g, int w) {
  const TriMesh& mesh = *g.mesh;
  VertexFan fan;
  const int b = g.start[static_cast<size_t>(w)], e = g.start[static_cast<size_t>(w) + 1];
  int u0 = -1;
  for (int k = b; k < e && u0 < 0; ++k)
    if (g.face_of[static_cast<size_t>(k)] >= 0) u0 = g.nbr[static_cast<size_t>(k)];
  if (u0 < 0) return fan;
  const int limit = e - b + 2;
  // Back up to the first spoke of an open fan.
  int first = u0;
  for (int step = 0; step < limit; ++step) {
    const int f = g.face(first, w);
    if (f < 0) break;
    const int prev = third(mesh, f, first, w);
    if (prev == u0) break;  // closed: any spoke starts it
    first = prev;
  }
  int u = first;
  fan.spoke.push_back(u);
  for (int step = 0; step < limit; ++step) {
    const int f = g.face(w, u);
    if (f < 0) break;
    const int x = third(mesh, f, w, u);
    fan.face.push_back(f);
    if (x == first) {
      fan.closed = true;
      break;
    }
    fan.spoke.push_back(x);
    u = x;
  }
  const Eigen::Vector3d W = mesh.V.row(w);
  const size_t m = fan.face.size();
  for (size_t k = 0; k < m; ++k) {
    const int a = fan.spoke[k], c = fan.spoke[(k + 1) % fan.spoke.size()];
    fan.cum.push_back(fan.total);
    const double ang = angle_between(mesh.V.row(a).transpose() - W, mesh.V.row(c).transpose() - W);
    fan.angle.push_back(ang);
    fan.total += ang;
  }
  return fan;
}

void faces_of(const MeshGraph& g, const SurfacePoint& p, std::vector<int>& out) {
  out.clear();
  switch (p.kind) {
    case SurfacePoint::Kind::Vertex: {
      const int b = g.start[static_cast<size_t>(p.v0)], e = g.start[static_cast<size_t>(p.v0) + 1];
      for (int k = b; k < e; ++k)
        if (g.face_of[static_cast<size_t>(k)] >= 0) out.push_back(g.face_of[static_cast<size_t>(k)]);
      break;
    }
    case SurfacePoint::Kind::Edge: {
      const int f0 = g.face(p.v0, p.v1), f1 = g.face(p.v1, p.v0);
      if (f0 >= 0) out.push_back(f0);
      if (f1 >= 0 && f1 != f0) out.push_back(f1);
      break;
    }
    case SurfacePoint::Kind::Face:
      out.push_back(p.face);
      break;
  }
  std::sort(out.begin(), out.end());
}

bool holds(const TriMesh& mesh, int f, const SurfacePoint& p) {
  const auto has = [&](int v) { return mesh.F(f, 0) == v || mesh.F(f, 1) == v || mesh.F(f, 2) == v; };
  switch (p.kind) {
    case SurfacePoint::Kind::Vertex: return has(p.v0);
    case SurfacePoint::Kind::Edge: return has(p.v0) && has(p.v1);
    case SurfacePoint::Kind::Face: return f == p.face;
  }
  return false;
}

int common_face(const MeshGraph& g, const SurfacePoint& p, const SurfacePoint& q) {
  const TriMesh& mesh = *g.mesh;
  const SurfacePoint& few = p.kind == SurfacePoint::Kind::Vertex ? q : p;
  const SurfacePoint& other = p.kind == SurfacePoint::Kind::Vertex ? p : q;
  switch (few.kind) {
    case SurfacePoint::Kind::Vertex: {
      const int b = g.start[static_cast<size_t>(few.v0)], e = g.start[static_cast<size_t>(few.v0) + 1];
      for (int k = b; k < e; ++k) {
        const int f = g.face_of[static_cast<size_t>(k)];
        if (f >= 0 && holds(mesh, f, other)) return f;
      }
      return -1;
    }
    case SurfacePoint::Kind::Edge: {
      const int f0 = g.face(few.v0, few.v1), f1 = g.face(few.v1, few.v0);
      if (f0 >= 0 && holds(mesh, f0, other)) return f0;
      if (f1 >= 0 && holds(mesh, f1, other)) return f1;
      return -1;
    }
    case SurfacePoint::Kind::Face:
      return holds(mesh, few.face, other) ? few.face : -1;
  }
  return -1;
}

bool share_face(const MeshGraph& g, const SurfacePoint& a, const SurfacePoint& b, const SurfacePoint& c) {
  const TriMesh& mesh = *g.mesh;
  switch (b.kind) {
    case SurfacePoint::Kind::Vertex: {
      const int s = g.start[static_cast<size_t>(b.v0)], e = g.start[static_cast<size_t>(b.v0) + 1];
      for (int k = s; k < e; ++k) {
        const int f = g.face_of[static_cast<size_t>(k)];
        if (f >= 0 && holds(mesh, f, a) && holds(mesh, f, c)) return true;
      }
      return false;
    }
    case SurfacePoint::Kind::Edge:
      for (int f : {g.face(b.v0, b.v1), g.face(b.v1, b.v0)})
        if (f >= 0 && holds(mesh, f, a) && holds(mesh, f, c)) return true;
      return false;
    case SurfacePoint::Kind::Face:
      return holds(mesh, b.face, a) && holds(mesh, b.face, c);
  }
  return false;
}

double fan_position(const TriMesh& mesh, int w, const VertexFan& fan, const Eigen::Vector3d& x, const std::vector<int>& faces) {
  const Eigen::Vector3d W = mesh.V.row(w), d = x - W;
  if (!(d.norm() > 0)) return NAN;
  for (size_t k = 0; k < fan.face.size(); ++k) {
    if (!std::binary_search(faces.begin(), faces.end(), fan.face[k])) continue;
    const double a = angle_between(mesh.V.row(fan.spoke[k]).transpose() - W, d);
    const double phi = fan.cum[k] + std::min(a, fan.angle[k]);
    return fan.closed ? std::fmod(phi, fan.total) : phi;
  }
  return NAN;
}

double wedge_angle(const VertexFan& fan, double a, double c, bool ccw) {
  if (fan.closed) {
    double d = ccw ? c - a : a - c;
    d = std::fmod(d, fan.total);
    if (d < 0) d += fan.total;
    return d;
  }
  const double d = ccw ? c - a : a - c;
  return d >= 0 ? d : INFINITY;
}

}  // namespace unfurl::curve_geometry
