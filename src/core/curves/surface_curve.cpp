#include "core/curves/surface_curve.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"

namespace unfurl {

SurfacePoint SurfacePoint::at_vertex(int v) {
  SurfacePoint p;
  p.kind = Kind::Vertex;
  p.v0 = v;
  return p;
}

SurfacePoint SurfacePoint::on_edge(int a, int b, double t) {
  SurfacePoint p;
  p.kind = Kind::Edge;
  p.v0 = a;
  p.v1 = b;
  p.t = t;
  return p;
}

SurfacePoint SurfacePoint::in_face(int f, const Eigen::Vector3d& b) {
  SurfacePoint p;
  p.kind = Kind::Face;
  p.face = f;
  p.bary = b;
  return p;
}

Eigen::Vector3d position(const TriMesh& mesh, const SurfacePoint& p) {
  switch (p.kind) {
    case SurfacePoint::Kind::Vertex:
      return mesh.V.row(p.v0).transpose();
    case SurfacePoint::Kind::Edge:
      return ((1 - p.t) * mesh.V.row(p.v0) + p.t * mesh.V.row(p.v1)).transpose();
    case SurfacePoint::Kind::Face:
      break;
  }
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) x += p.bary(k) * mesh.V.row(mesh.F(p.face, k)).transpose();
  return x;
}

MatrixX3d positions(const TriMesh& mesh, const SurfaceCurve& curve) {
  MatrixX3d X(static_cast<Eigen::Index>(curve.points.size()), 3);
  for (size_t i = 0; i < curve.points.size(); ++i) X.row(static_cast<Eigen::Index>(i)) = position(mesh, curve.points[i]).transpose();
  return X;
}

namespace {

// The faces a point of `set` lies in (sorted): a vertex's incident faces, an edge's one or two faces,
// a face. Built from one pass over the faces, keeping those of the vertices the curves use (cheap on a
// large mesh with a short curve).
class PointFaces {
 public:
  PointFaces(const TriMesh& mesh, const SurfaceCurveSet& set) : mesh_(mesh) {
    const int nv = mesh.num_vertices();
    slot_.assign(static_cast<size_t>(nv), -1);
    int used = 0;
    const auto use = [&](int v) {
      if (v >= 0 && v < nv && slot_[static_cast<size_t>(v)] < 0) slot_[static_cast<size_t>(v)] = used++;
    };
    for (const SurfaceCurve& c : set.curves)
      for (const SurfacePoint& p : c.points)
        if (p.kind != SurfacePoint::Kind::Face) use(p.v0), use(p.kind == SurfacePoint::Kind::Edge ? p.v1 : -1);
    start_.assign(static_cast<size_t>(used) + 1, 0);
    for (int f = 0; f < mesh.num_faces(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int v = mesh.F(f, k);
        if (v >= 0 && v < nv && slot_[static_cast<size_t>(v)] >= 0) ++start_[static_cast<size_t>(slot_[static_cast<size_t>(v)]) + 1];
      }
    for (int s = 0; s < used; ++s) start_[static_cast<size_t>(s) + 1] += start_[static_cast<size_t>(s)];
    faces_.resize(static_cast<size_t>(start_.back()));
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (int f = 0; f < mesh.num_faces(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int v = mesh.F(f, k);
        if (v >= 0 && v < nv && slot_[static_cast<size_t>(v)] >= 0) faces_[static_cast<size_t>(fill[static_cast<size_t>(slot_[static_cast<size_t>(v)])]++)] = f;
      }
  }

  // Whether a-b is an edge of the mesh (some face has both; a is a vertex the curves use).
  bool edge(int a, int b) const {
    for (int f : vertex_faces(a))
      if (has(f, b)) return true;
    return false;
  }

  std::vector<int> of(const SurfacePoint& p) const {
    std::vector<int> out;
    switch (p.kind) {
      case SurfacePoint::Kind::Vertex:
        out = vertex_faces(p.v0);
        break;
      case SurfacePoint::Kind::Edge:
        for (int f : vertex_faces(p.v0))
          if (has(f, p.v1)) out.push_back(f);
        break;
      case SurfacePoint::Kind::Face:
        out.push_back(p.face);
        break;
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

 private:
  std::vector<int> vertex_faces(int v) const {
    const int s = slot_[static_cast<size_t>(v)];
    return std::vector<int>(faces_.begin() + start_[static_cast<size_t>(s)], faces_.begin() + start_[static_cast<size_t>(s) + 1]);
  }
  bool has(int f, int v) const { return mesh_.F(f, 0) == v || mesh_.F(f, 1) == v || mesh_.F(f, 2) == v; }

  const TriMesh& mesh_;
  std::vector<int> slot_;  // per vertex, its row in start_ (-1: no curve uses it)
  std::vector<int> start_, faces_;
};

std::string point_where(const std::string& where, const SurfaceCurve& c, size_t k, size_t i) {
  std::ostringstream s;
  s << where << ": curve " << k;
  if (!c.name.empty()) s << " (" << c.name << ")";
  s << " point " << i;
  return s.str();
}

}  // namespace

void check_surface_curves(const TriMesh& mesh, const SurfaceCurveSet& set, const std::string& where) {
  const int nv = mesh.num_vertices(), nf = mesh.num_faces();
  if (set.vertex_count != nv)
    throw InvalidInput(error_message(where, "the curves were drawn on a mesh of " + std::to_string(set.vertex_count) +
                                                " vertices, this mesh has " + std::to_string(nv)));
  const PointFaces faces(mesh, set);
  for (size_t k = 0; k < set.curves.size(); ++k) {
    const SurfaceCurve& c = set.curves[k];
    const size_t need = c.closed ? 3 : 2;
    if (c.points.size() < need) {
      std::ostringstream s;
      s << where << ": curve " << k;
      if (!c.name.empty()) s << " (" << c.name << ")";
      throw InvalidInput(s.str() + ": " + (c.closed ? "a closed" : "an open") + " curve needs at least " +
                         std::to_string(need) + " points, it has " + std::to_string(c.points.size()));
    }
    for (size_t i = 0; i < c.points.size(); ++i) {
      const SurfacePoint& p = c.points[i];
      const auto fail = [&](const std::string& reason) { throw InvalidInput(point_where(where, c, k, i) + ": " + reason); };
      const auto vertex_ok = [&](int v) { return v >= 0 && v < nv; };
      switch (p.kind) {
        case SurfacePoint::Kind::Vertex:
          if (!vertex_ok(p.v0)) fail("vertex " + std::to_string(p.v0) + " is outside the mesh's 0.." + std::to_string(nv - 1));
          break;
        case SurfacePoint::Kind::Edge:
          if (!vertex_ok(p.v0) || !vertex_ok(p.v1))
            fail("edge " + std::to_string(p.v0) + "-" + std::to_string(p.v1) + " has a vertex outside the mesh's 0.." +
                 std::to_string(nv - 1));
          if (!faces.edge(p.v0, p.v1)) fail("vertices " + std::to_string(p.v0) + " and " + std::to_string(p.v1) + " are not joined by an edge");
          if (!(p.t >= 0 && p.t <= 1)) fail("edge parameter " + std::to_string(p.t) + " is outside [0, 1]");
          break;
        case SurfacePoint::Kind::Face:
          if (p.face < 0 || p.face >= nf) fail("face " + std::to_string(p.face) + " is outside the mesh's 0.." + std::to_string(nf - 1));
          if (!p.bary.allFinite() || p.bary.minCoeff() < -1e-9 || std::abs(p.bary.sum() - 1) > 1e-9)
            fail("barycentric coordinates must be finite, non-negative and sum to 1");
          break;
      }
    }
    const size_t segments = c.closed ? c.points.size() : c.points.size() - 1;
    for (size_t i = 0; i < segments; ++i) {
      const size_t j = (i + 1) % c.points.size();
      const std::vector<int> a = faces.of(c.points[i]), b = faces.of(c.points[j]);
      std::vector<int> common;
      std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
      if (common.empty())
        throw InvalidInput(point_where(where, c, k, i) + ": the segment to point " + std::to_string(j) +
                           " leaves the surface (the two points share no triangle)");
    }
  }
}

}  // namespace unfurl
