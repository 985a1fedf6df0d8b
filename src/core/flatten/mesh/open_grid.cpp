#include "core/flatten/mesh/open_grid.h"

#include <utility>

#include "core/flatten/charts/assemble_flattening.h"

namespace unfurl {

TriMesh open_grid_mesh(const SampledGrid& g) {
  TriMesh m;
  m.V = g.M;
  m.F = triangulate_grid(g);
  return m;
}

Flattening weld_grid_flattening(const SampledGrid& g, Flattening open) {
  const Eigen::VectorXi weld = grid_weld_map(g);
  for (Chart& c : open.charts)
    for (int& v : c.source_vertex) v = weld[v];
  MatrixX3d V(weld.maxCoeff() + 1, 3);
  for (Eigen::Index k = 0; k < weld.size(); ++k) V.row(weld[k]) = g.M.row(k);
  return assemble_flattening(open.method, V, std::move(open.charts), open.uv_scale_is_physical, std::move(open.notes));
}

}  // namespace unfurl
