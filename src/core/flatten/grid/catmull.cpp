#include "core/flatten/grid/catmull.h"

#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/charts/identity.h"
#include "core/flatten/grid/pieces.h"

namespace unfurl {

namespace {
// Mean polyline length of the curves C_.j (di = 1, along u) or C_i. (dj = 1, along v).
double mean_curve_length(const SampledGrid& g, bool along_u) {
  double total = 0;
  const int curves = along_u ? g.nv : g.nu, samples = along_u ? g.nu : g.nv;
  for (int c = 0; c < curves; ++c) {
    for (int k = 1; k < samples; ++k) {
      const int a = along_u ? g.index(k - 1, c) : g.index(c, k - 1);
      const int b = along_u ? g.index(k, c) : g.index(c, k);
      total += (g.M.row(b) - g.M.row(a)).norm();
    }
  }
  return total / curves;
}
}  // namespace

MatrixX2d catmull_uv(const SampledGrid& g, const CatmullOptions& opts) {
  const double W = opts.physical_scale ? mean_curve_length(g, true) : 1.0;
  const double H = opts.physical_scale ? mean_curve_length(g, false) : 1.0;
  MatrixX2d UV(g.M.rows(), 2);
  for (int i = 0; i < g.nu; ++i) {
    for (int j = 0; j < g.nv; ++j) {
      UV(g.index(i, j), 0) = W * i / (g.nu - 1);
      UV(g.index(i, j), 1) = H * j / (g.nv - 1);
    }
  }
  return UV;
}

Flattening flatten_catmull(const SampledGrid& g, const CatmullOptions& opts) {
  // One chart: every grid sample with its parameter-space point, the grid's triangles; no layout.
  const Eigen::VectorXi weld = grid_weld_map(g);
  Chart c;
  c.mesh.V = g.M;
  c.mesh.F = triangulate_grid(g);
  c.mesh.UV = catmull_uv(g, opts);
  c.mesh.FUV = c.mesh.F;
  c.source_vertex.assign(weld.data(), weld.data() + weld.size());
  c.figures.method = "catmull";
  c.faces_id = IdentityHash().add(grid_identity(g)).add(std::string("whole grid")).value();
  c.id = IdentityHash().add(c.faces_id).add(std::string("catmull")).add(static_cast<int>(opts.physical_scale)).value();
  MatrixX3d V(weld.maxCoeff() + 1, 3);
  for (int k = 0; k < weld.size(); ++k) V.row(weld[k]) = g.M.row(k);
  std::vector<Chart> charts;
  charts.push_back(std::move(c));
  return assemble_flattening("catmull", V, std::move(charts), opts.physical_scale);
}

}  // namespace unfurl
