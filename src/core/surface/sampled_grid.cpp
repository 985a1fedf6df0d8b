#include "core/surface/sampled_grid.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numeric>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/mesh/disjoint_sets.h"
#include "core/surface/surface_normal.h"

namespace unfurl {

SampledGrid sample_grid(const ParametricSurface& s, int nu, int nv) {
  if (nu < 2 || nv < 2 || nu > 20000 || nv > 20000) {
    std::ostringstream os;
    os << "grid " << nu << "x" << nv << " is out of range (each side from 2 to 20000)";
    throw InvalidInput(error_message(s.name(), os.str()));
  }
  SampledGrid g;
  g.nu = nu;
  g.nv = nv;
  g.domain = s.domain();
  g.surface_name = s.name();
  g.u = Eigen::VectorXd::LinSpaced(nu, g.domain.u0, g.domain.u1);
  g.v = Eigen::VectorXd::LinSpaced(nv, g.domain.v0, g.domain.v1);
  g.M.resize(static_cast<Eigen::Index>(nu) * nv, 3);
  g.N.resize(static_cast<Eigen::Index>(nu) * nv, 3);
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      const int k = g.index(i, j);
      const SurfaceDerivatives d = s.derivatives(g.u[i], g.v[j]);
      Eigen::Vector3d n = d.xu.cross(d.xv);
      const double len = n.norm();
      if (std::isfinite(len) && len > 1e-10 * d.xu.norm() * d.xv.norm() && len > 0) {
        n /= len;
      } else {
        n = unit_normal(s, g.u[i], g.v[j]);
      }
      if (!d.x.allFinite() || !n.allFinite()) {
        std::ostringstream os;
        os << "sample (" << i << ", " << j << ") at u=" << g.u[i] << ", v=" << g.v[j] << " is not finite";
        throw InvalidInput(error_message(s.name(), os.str()));
      }
      g.M.row(k) = d.x.transpose();
      g.N.row(k) = n.transpose();
    }
  }
  // Samples that coincide up to rounding (poles, periodic seams, collapsed ends) are made
  // bit-identical, so that zero-length chords are exactly zero downstream.
  const Eigen::VectorXi weld = grid_weld_map(g);
  std::vector<int> first(static_cast<size_t>(weld.maxCoeff() + 1), -1);
  for (int k = 0; k < weld.size(); ++k) {
    int& f = first[static_cast<size_t>(weld[k])];
    if (f < 0) {
      f = k;
    } else {
      g.M.row(k) = g.M.row(f);
    }
  }
  return g;
}

double coincidence_tolerance(const SampledGrid& g) {
  if (g.M.rows() == 0) return 1e-9;
  const Eigen::Vector3d lo = g.M.colwise().minCoeff().transpose();
  const Eigen::Vector3d hi = g.M.colwise().maxCoeff().transpose();
  return 1e-9 * std::max(1.0, (hi - lo).norm());
}

Eigen::VectorXi grid_weld_map(const SampledGrid& g) {
  // Coincident samples can only be grid neighbours along a collapsed row/column, or the two ends of
  // a periodic direction; union them with a tolerance relative to the grid's size.
  const double tol = coincidence_tolerance(g);
  const int n = g.nu * g.nv;
  DisjointSets sets(n);
  auto same = [&](int a, int b) { return (g.M.row(a) - g.M.row(b)).norm() <= tol; };
  auto unite = [&](int a, int b) {
    if (same(a, b)) sets.unite(a, b);
  };
  for (int i = 0; i < g.nu; ++i) {
    for (int j = 0; j < g.nv; ++j) {
      if (i + 1 < g.nu) unite(g.index(i + 1, j), g.index(i, j));
      if (j + 1 < g.nv) unite(g.index(i, j + 1), g.index(i, j));
    }
  }
  // The two ends of a direction are welded where the whole end closes on the other (a periodic
  // direction); ends that only touch, as a Moebius band's do at its centre line, stay apart.
  bool closed_u = true, closed_v = true;
  for (int j = 0; j < g.nv; ++j) closed_u = closed_u && same(g.index(g.nu - 1, j), g.index(0, j));
  for (int i = 0; i < g.nu; ++i) closed_v = closed_v && same(g.index(i, g.nv - 1), g.index(i, 0));
  if (closed_u)
    for (int j = 0; j < g.nv; ++j) sets.unite(g.index(g.nu - 1, j), g.index(0, j));
  if (closed_v)
    for (int i = 0; i < g.nu; ++i) sets.unite(g.index(i, g.nv - 1), g.index(i, 0));
  Eigen::VectorXi map(n);
  std::vector<int> compact(n, -1);
  int next = 0;
  for (int k = 0; k < n; ++k) {
    const int r = sets.find(k);
    if (compact[r] < 0) compact[r] = next++;
    map[k] = compact[r];
  }
  return map;
}

MatrixX3i triangulate_grid(const SampledGrid& g) {
  const double tol = coincidence_tolerance(g);
  auto same = [&](int a, int b) { return (g.M.row(a) - g.M.row(b)).norm() <= tol; };
  std::vector<Eigen::Vector3i> tris;
  tris.reserve(static_cast<size_t>(grid_triangle_count(g.nu, g.nv)));
  for (int i = 1; i < g.nu; ++i) {
    for (int j = 1; j < g.nv; ++j) {
      const int a = g.index(i - 1, j - 1), b = g.index(i, j - 1), c = g.index(i - 1, j), d = g.index(i, j);
      if (!same(a, b) && !same(b, c) && !same(a, c)) tris.emplace_back(a, b, c);
      if (!same(c, b) && !same(b, d) && !same(c, d)) tris.emplace_back(c, b, d);
    }
  }
  MatrixX3i F(static_cast<Eigen::Index>(tris.size()), 3);
  for (size_t t = 0; t < tris.size(); ++t) F.row(static_cast<Eigen::Index>(t)) = tris[t].transpose();
  return F;
}

TriMesh grid_to_mesh(const SampledGrid& g, const MatrixX2d& UV) {
  const Eigen::VectorXi map = grid_weld_map(g);
  TriMesh m;
  m.V.resize(map.maxCoeff() + 1, 3);
  for (int k = 0; k < map.size(); ++k) m.V.row(map[k]) = g.M.row(k);
  const MatrixX3i G = triangulate_grid(g);
  m.F.resize(G.rows(), 3);
  for (Eigen::Index f = 0; f < G.rows(); ++f)
    for (int c = 0; c < 3; ++c) m.F(f, c) = map[G(f, c)];
  if (UV.rows() > 0) {
    if (UV.rows() != g.M.rows())
      throw InvalidInput(error_message("grid_to_mesh", "UV must have one row per grid point"));
    m.UV = UV;
    m.FUV = G;
  }
  return m;
}

}  // namespace unfurl
