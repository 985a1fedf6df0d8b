#include "core/flatten/grid/grid_piece.h"

#include <algorithm>
#include <cmath>

#include "core/mesh/disjoint_sets.h"

namespace unfurl {

QuadMask QuadMask::all_free(int nu, int nv) {
  QuadMask m;
  m.nu = nu;
  m.nv = nv;
  m.taken.assign(static_cast<size_t>(std::max(0, nu - 1) * std::max(0, nv - 1)), 0);
  return m;
}

bool QuadMask::strip_free(int i, int j0, int j1) const {
  if (i < 1 || i >= nu) return false;
  for (int j = j0 + 1; j <= j1; ++j)
    if (!is_free(i, j)) return false;
  return true;
}

int QuadMask::free_count() const {
  return static_cast<int>(std::count(taken.begin(), taken.end(), static_cast<unsigned char>(0)));
}

double curve_error_cr(const SampledGrid& g, const MatrixX2d& P, int i, int j0, int j1) {
  double sum = 0;
  int count = 0;
  for (int j = j0; j < j1; ++j) {
    const double d3 = (g.M.row(g.index(i, j + 1)) - g.M.row(g.index(i, j))).norm();
    if (!(d3 > 0)) continue;
    const double d2 = (P.row(g.index(i, j + 1)) - P.row(g.index(i, j))).norm();
    sum += std::abs(d3 - d2) / d3;
    ++count;
  }
  return count > 0 ? sum / count : 0.0;
}

SampledGrid transpose_grid(const SampledGrid& g) {
  SampledGrid t;
  t.nu = g.nv;
  t.nv = g.nu;
  t.u = g.v;
  t.v = g.u;
  t.domain = {g.domain.v0, g.domain.v1, g.domain.u0, g.domain.u1, g.domain.periodic_v, g.domain.periodic_u};
  t.surface_name = g.surface_name;
  t.M.resize(g.M.rows(), 3);
  t.N.resize(g.N.rows(), 3);
  for (int i = 0; i < g.nu; ++i)
    for (int j = 0; j < g.nv; ++j) {
      t.M.row(t.index(j, i)) = g.M.row(g.index(i, j));
      t.N.row(t.index(j, i)) = -g.N.row(g.index(i, j));
    }
  return t;
}

CurveMetricSummary summarize_curve_metric(const std::vector<double>& metric) {
  CurveMetricSummary s;
  int n = 0;
  for (double v : metric) {
    if (!std::isfinite(v)) continue;
    s.mean += v;
    s.max = std::max(s.max, v);
    ++n;
  }
  if (n > 0) s.mean /= n;
  return s;
}

GridPiece transpose_piece(const GridPiece& p) {
  GridPiece t = p;
  t.curve.family = p.curve.family == InitialCurve::Family::U ? InitialCurve::Family::V : InitialCurve::Family::U;
  t.rect = {p.rect.j0, p.rect.j1, p.rect.i0, p.rect.i1};
  t.P.resize(p.P.rows(), 2);
  for (int i = p.rect.i0; i <= p.rect.i1; ++i)
    for (int j = p.rect.j0; j <= p.rect.j1; ++j) {
      const Eigen::Vector2d q = p.p(i, j);
      t.P.row(t.local(j, i)) << -q.x(), q.y();
    }
  return t;
}

QuadMask transpose_mask(const QuadMask& m) {
  QuadMask t = QuadMask::all_free(m.nv, m.nu);
  for (int i = 1; i < m.nu; ++i)
    for (int j = 1; j < m.nv; ++j)
      if (!m.is_free(i, j)) t.take(j, i);
  return t;
}

std::vector<int> pole_runs(const SampledGrid& g, const IndexRect& r) {
  const double tol = coincidence_tolerance(g);
  const int nj = r.nj(), n = r.ni() * nj;
  auto same = [&](int i1, int j1, int i2, int j2) { return (g.M.row(g.index(i1, j1)) - g.M.row(g.index(i2, j2))).norm() <= tol; };
  DisjointSets runs(n);
  for (int i = r.i0; i <= r.i1; ++i)
    for (int j = r.j0; j <= r.j1; ++j) {
      const int l = (i - r.i0) * nj + (j - r.j0);
      if (j > r.j0 && same(i, j - 1, i, j)) runs.unite(l - 1, l);
      if (i > r.i0 && same(i - 1, j, i, j)) runs.unite(l - nj, l);
    }
  std::vector<int> first(static_cast<size_t>(n), -1), out(static_cast<size_t>(n));
  for (int l = 0; l < n; ++l) {
    int& f = first[static_cast<size_t>(runs.find(l))];
    if (f < 0) f = l;
    out[static_cast<size_t>(l)] = f;
  }
  return out;
}

}  // namespace unfurl
