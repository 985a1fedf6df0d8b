#include "core/curves/surface_distance.h"

#include <algorithm>

#include "core/error.h"
#include "core/flatten/mesh/shortest_edge_path.h"
#include "core/geometry/heat_geodesic.h"

namespace unfurl {

const char* distance_method_name(DistanceMethod m) { return m == DistanceMethod::heat ? "heat" : "edges"; }

Eigen::VectorXd surface_distance(const MeshGraph& g, const std::vector<SurfacePoint>& sources, DistanceMethod method) {
  const TriMesh& mesh = *g.mesh;
  if (sources.empty()) throw InvalidInput(error_message("distance", "no source point"));
  for (size_t k = 0; k < sources.size(); ++k) {
    SurfaceCurve c;
    c.points = {sources[k], sources[k]};
    check_surface_curves(mesh, SurfaceCurveSet{mesh.num_vertices(), {c}}, "distance source " + std::to_string(k));
  }
  if (method == DistanceMethod::heat) {
    std::vector<HeatSource> heat;
    for (const SurfacePoint& p : sources) switch (p.kind) {
        case SurfacePoint::Kind::Vertex: heat.push_back({p.v0, 1.0}); break;
        case SurfacePoint::Kind::Edge:
          if (p.t < 1) heat.push_back({p.v0, 1 - p.t});
          if (p.t > 0) heat.push_back({p.v1, p.t});
          break;
        case SurfacePoint::Kind::Face:
          for (int k = 0; k < 3; ++k)
            if (p.bary(k) > 0) heat.push_back({mesh.F(p.face, k), p.bary(k)});
          break;
      }
    return HeatGeodesic(mesh).distance(heat).distance;
  }
  std::vector<int> vs;
  for (const SurfacePoint& p : sources) switch (p.kind) {
      case SurfacePoint::Kind::Vertex: vs.push_back(p.v0); break;
      case SurfacePoint::Kind::Edge: vs.push_back(p.t <= 0.5 ? p.v0 : p.v1); break;
      case SurfacePoint::Kind::Face: {
        Eigen::Index k = 0;
        p.bary.maxCoeff(&k);
        vs.push_back(mesh.F(p.face, static_cast<int>(k)));
        break;
      }
    }
  const std::vector<double> d = edge_distances(g, vs);
  return Eigen::Map<const Eigen::VectorXd>(d.data(), static_cast<Eigen::Index>(d.size()));
}

}  // namespace unfurl
