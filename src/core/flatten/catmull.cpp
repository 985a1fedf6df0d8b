#include "core/flatten/catmull.h"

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
  Flattening out;
  out.method = "catmull";
  out.mesh = grid_to_mesh(g, catmull_uv(g, opts));
  out.piece = Eigen::VectorXi::Zero(out.mesh.num_faces());
  out.num_pieces = 1;
  out.uv_scale_is_physical = opts.physical_scale;
  return out;
}

}  // namespace unfurl
