#include "core/geometry/sampled_mesh.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "core/surface/fundamental_forms.h"
#include "core/surface/sampled_grid.h"

namespace unfurl::test {

SampledMesh sample_mesh(const SurfacePtr& s, int nu, int nv) {
  const SampledGrid g = sample_grid(*s, nu, nv);
  SampledMesh m;
  m.surface = s;
  m.mesh = grid_to_mesh(g);
  m.du = g.u[1] - g.u[0];
  m.dv = g.v[1] - g.v[0];
  const Eigen::VectorXi weld = grid_weld_map(g);
  m.param.resize(m.mesh.num_vertices(), 2);
  for (int i = g.nu - 1; i >= 0; --i)  // first grid row wins: the seam vertex takes u = u0
    for (int j = g.nv - 1; j >= 0; --j) m.param.row(weld[g.index(i, j)]) << g.u[i], g.v[j];
  return m;
}

void jitter_parameters(SampledMesh& m, double fraction, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-fraction, fraction);
  const ParamDomain d = m.surface->domain();
  const double eps = 1e-9;
  for (int i = 0; i < m.mesh.num_vertices(); ++i) {
    const double u = m.param(i, 0), v = m.param(i, 1);
    const double a = U(rng), b = U(rng);
    const bool inside_u = u > d.u0 + eps && u < d.u1 - eps;
    const bool inside_v = v > d.v0 + eps && v < d.v1 - eps;
    if (!inside_u || !inside_v) continue;
    const double nu = u + a * m.du, nv = v + b * m.dv;
    m.param.row(i) << nu, nv;
    m.mesh.V.row(i) = m.surface->position(nu, nv).transpose();
  }
}

ExactCurvature exact_curvature(const SampledMesh& m) {
  const int n = m.mesh.num_vertices();
  ExactCurvature e{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    const FundamentalForms f = fundamental_forms(*m.surface, m.param(i, 0), m.param(i, 1));
    e.K[i] = gaussian_curvature(f);
    e.H[i] = mean_curvature(f);
    const Eigen::Vector2d k = principal_curvatures(f);
    e.k1[i] = k[0];
    e.k2[i] = k[1];
  }
  return e;
}

std::vector<int> select_vertices(const SampledMesh& m, const std::function<bool(double, double)>& keep) {
  std::vector<int> out;
  for (int i = 0; i < m.mesh.num_vertices(); ++i)
    if (keep(m.param(i, 0), m.param(i, 1))) out.push_back(i);
  return out;
}

double max_error(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const std::vector<int>& sel) {
  double e = 0;
  for (int i : sel) e = std::max(e, std::abs(a[i] - b[i]));
  return e;
}

}  // namespace unfurl::test
