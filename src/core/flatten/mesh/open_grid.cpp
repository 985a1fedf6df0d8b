#include "core/flatten/mesh/open_grid.h"

#include <utility>
#include <vector>

#include "core/flatten/charts/assemble_flattening.h"
#include "core/mesh/disjoint_sets.h"

namespace unfurl {

TriMesh open_grid_mesh(const SampledGrid& g) {
  TriMesh m;
  m.V = g.M;
  m.F = triangulate_grid(g);
  // Runs of grid neighbours at one surface point (a row collapsed onto a pole) are one vertex: the
  // first of the run. Left apart, the pole would open into a slit whose fan of triangles folds over
  // itself in the plane. The run's other samples stay in V, in no face.
  const double tol = coincidence_tolerance(g);
  DisjointSets runs(g.nu * g.nv);
  auto same = [&](int a, int b) { return (g.M.row(a) - g.M.row(b)).norm() <= tol; };
  for (int i = 0; i < g.nu; ++i)
    for (int j = 0; j < g.nv; ++j) {
      if (j > 0 && same(g.index(i, j - 1), g.index(i, j))) runs.unite(g.index(i, j - 1), g.index(i, j));
      if (i > 0 && same(g.index(i - 1, j), g.index(i, j))) runs.unite(g.index(i - 1, j), g.index(i, j));
    }
  std::vector<int> first(static_cast<size_t>(g.nu) * static_cast<size_t>(g.nv), -1);
  for (int k = 0; k < g.nu * g.nv; ++k) {
    int& r = first[static_cast<size_t>(runs.find(k))];
    if (r < 0) r = k;
  }
  for (Eigen::Index t = 0; t < m.F.rows(); ++t)
    for (int c = 0; c < 3; ++c) m.F(t, c) = first[static_cast<size_t>(runs.find(m.F(t, c)))];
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
