#include "core/flatten/open_grid.h"

#include <utility>

namespace unfurl {

TriMesh open_grid_mesh(const SampledGrid& g) {
  TriMesh m;
  m.V = g.M;
  m.F = triangulate_grid(g);
  return m;
}

Flattening weld_grid_flattening(const SampledGrid& g, Flattening open) {
  const Eigen::VectorXi weld = grid_weld_map(g);
  Flattening out = std::move(open);
  const MatrixX3i F = out.mesh.F;
  out.mesh.V.resize(weld.maxCoeff() + 1, 3);
  for (Eigen::Index k = 0; k < weld.size(); ++k) out.mesh.V.row(weld[k]) = g.M.row(k);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) out.mesh.F(f, k) = weld[F(f, k)];
  out.mesh.FUV = F;  // UV row = grid sample
  return out;
}

}  // namespace unfurl
