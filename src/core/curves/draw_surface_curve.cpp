#include "core/curves/draw_surface_curve.h"

#include <string>

#include "core/error.h"
#include "core/flatten/mesh/shortest_edge_path.h"

namespace unfurl {

namespace {

bool same_point(const SurfacePoint& a, const SurfacePoint& b) {
  if (a.kind != b.kind) return false;
  switch (a.kind) {
    case SurfacePoint::Kind::Vertex: return a.v0 == b.v0;
    case SurfacePoint::Kind::Edge: return a.v0 == b.v0 && a.v1 == b.v1 && a.t == b.t;
    case SurfacePoint::Kind::Face: return a.face == b.face && a.bary == b.bary;
  }
  return false;
}

}  // namespace

SurfaceCurve draw_surface_curve(const MeshGraph& g, const std::vector<SurfacePoint>& picks, bool closed,
                                const std::string& name) {
  const TriMesh& mesh = *g.mesh;
  const int nv = mesh.num_vertices(), nf = mesh.num_faces();
  std::vector<int> vert(picks.size());
  for (size_t k = 0; k < picks.size(); ++k) {
    const SurfacePoint& p = picks[k];
    const std::string where = "pick " + std::to_string(k);
    switch (p.kind) {
      case SurfacePoint::Kind::Vertex:
        if (p.v0 < 0 || p.v0 >= nv) throw InvalidInput(error_message(where, "vertex outside the mesh"));
        vert[k] = p.v0;
        break;
      case SurfacePoint::Kind::Edge:
        if (p.v0 < 0 || p.v0 >= nv || p.v1 < 0 || p.v1 >= nv || g.entry(p.v0, p.v1) < 0)
          throw InvalidInput(error_message(where, "not on an edge of the mesh"));
        if (!(p.t >= 0 && p.t <= 1)) throw InvalidInput(error_message(where, "edge parameter outside [0, 1]"));
        vert[k] = p.t <= 0.5 ? p.v0 : p.v1;
        break;
      case SurfacePoint::Kind::Face: {
        if (p.face < 0 || p.face >= nf) throw InvalidInput(error_message(where, "face outside the mesh"));
        if (!(p.bary.allFinite() && p.bary.minCoeff() >= -1e-9 && std::abs(p.bary.sum() - 1) <= 1e-9))
          throw InvalidInput(error_message(where, "barycentric coordinates not >= 0 summing to 1"));
        int c = 0;
        p.bary.maxCoeff(&c);
        vert[k] = mesh.F(p.face, c);
        break;
      }
    }
  }
  SurfaceCurve curve;
  curve.name = name;
  curve.closed = closed;
  const auto push = [&](const SurfacePoint& p) {
    if (curve.points.empty() || !same_point(curve.points.back(), p)) curve.points.push_back(p);
  };
  if (picks.empty()) throw InvalidInput(error_message("curve", "no points picked"));
  if (!closed && picks.front().kind != SurfacePoint::Kind::Vertex) push(picks.front());
  push(SurfacePoint::at_vertex(vert[0]));
  const size_t legs = closed ? picks.size() : picks.size() - 1;
  EdgePathSearch search(g);
  for (size_t k = 0; k < legs; ++k) {
    const size_t k1 = (k + 1) % picks.size();
    if (vert[k] == vert[k1]) continue;
    const std::vector<int> path = search.path(vert[k], vert[k1]);
    if (path.empty())
      throw InvalidInput(error_message("picks " + std::to_string(k) + " and " + std::to_string(k1), "not joined by any path"));
    for (size_t j = 1; j < path.size(); ++j) push(SurfacePoint::at_vertex(path[j]));
  }
  if (closed) {
    if (curve.points.size() > 1 && same_point(curve.points.back(), curve.points.front())) curve.points.pop_back();
    if (curve.points.size() < 3) throw InvalidInput(error_message("curve", "a closed curve needs 3 distinct vertices"));
  } else {
    if (picks.back().kind != SurfacePoint::Kind::Vertex) push(picks.back());
    if (curve.points.size() < 2) throw InvalidInput(error_message("curve", "an open curve needs 2 distinct points"));
  }
  return curve;
}

}  // namespace unfurl
