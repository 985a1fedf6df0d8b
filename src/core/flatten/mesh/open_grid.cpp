#include "core/flatten/mesh/open_grid.h"

#include <utility>
#include <vector>

#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/grid/grid_piece.h"

namespace unfurl {

TriMesh open_grid_mesh(const SampledGrid& g) {
  TriMesh m;
  m.V = g.M;
  m.F = triangulate_grid(g);
  // Runs of grid neighbours at one surface point (a row collapsed onto a pole) are one vertex: the
  // first of the run. Left apart, the pole would open into a slit whose fan of triangles folds over
  // itself in the plane. The run's other samples stay in V, in no face.
  const std::vector<int> first = pole_runs(g, {0, g.nu - 1, 0, g.nv - 1});  // local order = grid order
  for (Eigen::Index t = 0; t < m.F.rows(); ++t)
    for (int c = 0; c < 3; ++c) m.F(t, c) = first[static_cast<size_t>(m.F(t, c))];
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
