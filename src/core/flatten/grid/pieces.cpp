#include "core/flatten/grid/pieces.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "core/error.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/charts/identity.h"
#include "core/flatten/charts/layout_charts.h"
#include "core/flatten/charts/piece_outcome.h"
#include "core/flatten/grid/piece_growth.h"
#include "core/geometry/polyline_curvature.h"

namespace unfurl {

namespace {
using Family = InitialCurve::Family;

// The longest run [from, to] along the u-family curve i whose quads on one side are all free.
std::optional<InitialCurve> free_run(const QuadMask& mask, int i) {
  std::optional<InitialCurve> best;
  for (int side : {i, i + 1}) {  // quad columns left (i) and right (i+1) of the curve
    if (side < 1 || side >= mask.nu) continue;
    int j = 1;
    while (j < mask.nv) {
      if (!mask.is_free(side, j)) {
        ++j;
        continue;
      }
      const int start = j;
      while (j < mask.nv && mask.is_free(side, j)) ++j;
      const int from = start - 1, to = j - 1;
      if (!best || to - from > best->to - best->from) best = InitialCurve{Family::U, i, from, to};
    }
  }
  return best;
}

QuadMask masked_part(const QuadMask& m, const std::optional<IndexRect>& part) {
  QuadMask out = m;
  if (!part) return out;
  for (int i = 1; i < m.nu; ++i)
    for (int j = 1; j < m.nv; ++j)
      if (!(part->contains(i - 1, j - 1) && part->contains(i, j))) out.take(i, j);
  return out;
}

void take_piece(QuadMask& mask, const GridPiece& p) {
  for (int i = p.rect.i0 + 1; i <= p.rect.i1; ++i)
    for (int j = p.rect.j0 + 1; j <= p.rect.j1; ++j) mask.take(i, j);
}

// Develops around c (either family) on g and returns the piece expressed on g.
GridPiece develop_any(const SampledGrid& g, const SampledGrid& gt, const InitialCurve& c, const QuadMask& mask,
                      const DevelopFn& develop, const GrowOptions& grow) {
  if (c.family == Family::U) return develop(g, c, mask, grow);
  InitialCurve ct = c;
  ct.family = Family::U;
  return transpose_piece(develop(gt, ct, transpose_mask(mask), grow));
}

int quads(const GridPiece& p) { return (p.rect.ni() - 1) * (p.rect.nj() - 1); }

bool same_point(const SampledGrid& g, int a, int b, double tol) { return (g.M.row(a) - g.M.row(b)).norm() <= tol; }
}  // namespace

double mean_geodesic_curvature(const SampledGrid& g, int i, int j0, int j1) {
  const int n = j1 - j0 + 1;
  if (n < 3) return INFINITY;
  MatrixX3d P(n, 3), N(n, 3);
  for (int j = j0; j <= j1; ++j) {
    P.row(j - j0) = g.M.row(g.index(i, j));
    N.row(j - j0) = g.N.row(g.index(i, j));
  }
  const PolylineCurvature c = polyline_geodesic_curvature(P, N, false);
  // A curve collapsed to a point (a pole row) has no direction to develop along.
  return c.kg.array().isFinite().any() ? c.mean_abs_kg : INFINITY;
}

std::optional<InitialCurve> choose_initial_curve(const SampledGrid& g, const QuadMask& mask, const DevelopFn& develop,
                                                 const PiecesOptions& opts) {
  const SampledGrid gt = transpose_grid(g);
  const QuadMask mt = transpose_mask(mask);
  std::vector<InitialCurve> candidates;
  for (int i = 0; i < g.nu; ++i)
    if (auto r = free_run(mask, i)) candidates.push_back(*r);
  for (int j = 0; j < g.nv; ++j)
    if (auto r = free_run(mt, j)) candidates.push_back({Family::V, r->index, r->from, r->to});
  if (candidates.empty()) return std::nullopt;

  if (opts.rule == AutoRule::LeastGeodesicCurvature) {
    double best = INFINITY;
    size_t best_len = 0;
    std::optional<InitialCurve> pick;
    for (const InitialCurve& c : candidates) {
      const double k = c.family == Family::U ? mean_geodesic_curvature(g, c.index, c.from, c.to)
                                             : mean_geodesic_curvature(gt, c.index, c.from, c.to);
      const size_t len = static_cast<size_t>(c.to - c.from);
      if (!std::isfinite(k)) continue;
      // Ties (several geodesics) go to the longest run, then to the first found.
      if (k < best - 1e-12 || (std::abs(k - best) <= 1e-12 && len > best_len)) {
        best = k;
        best_len = len;
        pick = c;
      }
    }
    if (pick) return pick;
    return candidates.front();  // only collapsed curves are left: any of them borders the free quads
  }
  // LargestPiece: an evenly spaced subset of each family's candidates.
  std::optional<InitialCurve> pick;
  int best_quads = -1;
  for (Family fam : {Family::U, Family::V}) {
    std::vector<InitialCurve> fc;
    for (const InitialCurve& c : candidates)
      if (c.family == fam) fc.push_back(c);
    const size_t n = fc.size(), step = std::max<size_t>(1, n / static_cast<size_t>(std::max(1, opts.max_candidates)));
    for (size_t k = 0; k < n; k += step) {
      const int q = quads(develop_any(g, gt, fc[k], mask, develop, opts.grow));
      if (q > best_quads) {
        best_quads = q;
        pick = fc[k];
      }
    }
  }
  return pick;
}

std::vector<GridPiece> flatten_pieces(const SampledGrid& g, const DevelopFn& develop, const PiecesOptions& opts,
                                      const DevelopFn& probe) {
  if (!opts.curve_grow.empty() && opts.curve_grow.size() != opts.curves.size())
    throw InvalidInput(error_message("curve_grow", "needs one entry per explicit curve"));
  if (opts.free_quads && (opts.free_quads->nu != g.nu || opts.free_quads->nv != g.nv))
    throw InvalidInput(error_message("free_quads", "the mask is " + std::to_string(opts.free_quads->nu) + "x" +
                                                       std::to_string(opts.free_quads->nv) + ", the grid " +
                                                       std::to_string(g.nu) + "x" + std::to_string(g.nv)));
  QuadMask mask = masked_part(opts.free_quads ? *opts.free_quads : QuadMask::all_free(g.nu, g.nv), opts.part);
  const SampledGrid gt = transpose_grid(g);
  const int free_at_start = std::max(mask.free_count(), 1);
  std::vector<GridPiece> pieces;
  auto add = [&](const InitialCurve& c, const GrowOptions& grow, bool automatic) {
    check_cancel(opts.progress, "pieces");
    const auto t0 = std::chrono::steady_clock::now();
    GridPiece p = develop_any(g, gt, c, mask, develop, grow);
    p.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    p.automatic = automatic;
    if (quads(p) == 0) return false;
    take_piece(mask, p);
    pieces.push_back(std::move(p));
    if (opts.progress) opts.progress->fraction = 1.0 - static_cast<double>(mask.free_count()) / free_at_start;
    return true;
  };
  for (size_t k = 0; k < opts.curves.size(); ++k) {
    const InitialCurve r = resolve_curve(g, opts.curves[k]);
    if (!add(r, opts.curve_grow.empty() ? opts.grow : opts.curve_grow[k], false)) {
      const std::string name = std::string(r.family == Family::U ? "u=" : "v=") + std::to_string(r.index);
      throw InvalidInput(
          error_message("curve " + name, "has no free quad next to it (already flattened or outside the part)"));
    }
  }
  if (opts.auto_cover) {
    while (mask.free_count() > 0) {
      check_cancel(opts.progress, "pieces");
      const auto c = choose_initial_curve(g, mask, probe ? probe : develop, opts);
      if (!c || !add(*c, opts.grow, true))
        throw SolverError(error_message("pieces", "automatic cover made no progress"));
    }
  }
  if (opts.progress) opts.progress->fraction = 1.0;
  return pieces;
}

std::uint64_t grid_identity(const SampledGrid& g) {
  return IdentityHash().add(std::string("grid")).add(g.nu).add(g.nv).add_matrix(g.M).value();
}

Chart grid_chart(const SampledGrid& g, const GridPiece& p, const std::string& method, std::uint64_t options_id,
                 std::uint64_t grid_id) {
  const Eigen::VectorXi weld = grid_weld_map(g);
  return grid_chart(g, weld, p, method, options_id, grid_id);
}

Chart grid_chart(const SampledGrid& g, const Eigen::VectorXi& weld, const GridPiece& p, const std::string& method,
                 std::uint64_t options_id, std::uint64_t grid_id) {
  const double tol = coincidence_tolerance(g);
  Chart c;
  const Eigen::Index n = p.P.rows(), max_f = 2L * (p.rect.ni() - 1) * (p.rect.nj() - 1);
  c.mesh.V.resize(n, 3);
  c.source_vertex.resize(static_cast<size_t>(n));
  for (int i = p.rect.i0; i <= p.rect.i1; ++i)
    for (int j = p.rect.j0; j <= p.rect.j1; ++j) {
      const int l = p.local(i, j);
      c.mesh.V.row(l) = g.M.row(g.index(i, j));
      c.source_vertex[static_cast<size_t>(l)] = weld[g.index(i, j)];
    }
  c.mesh.F.resize(max_f, 3);
  c.curve_error.resize(max_f);
  Eigen::Index f = 0;
  double strip_metric = 0;  // set per strip below, read by emit
  auto emit = [&](int i1, int j1, int i2, int j2, int i3, int j3) {
    const int a = g.index(i1, j1), b = g.index(i2, j2), d = g.index(i3, j3);
    if (same_point(g, a, b, tol) || same_point(g, b, d, tol) || same_point(g, a, d, tol)) return;
    c.mesh.F.row(f) << p.local(i1, j1), p.local(i2, j2), p.local(i3, j3);
    c.curve_error[f] = strip_metric;
    ++f;
  };
  // The metric of the curve bounding each strip on the far side from the initial curve; curves are
  // C_i. for u-family pieces, C_.j for v-family ones (curve_metric runs along that family).
  const bool u_family = p.curve.family == InitialCurve::Family::U;
  const int c0 = u_family ? p.rect.i0 : p.rect.j0, ic = p.curve.index;
  auto metric_of_strip = [&](int a) {  // strip between curves a-1 and a
    const int far = a - 1 < ic ? a - 1 : a;
    const size_t k2 = static_cast<size_t>(far - c0);
    return k2 < p.curve_metric.size() ? p.curve_metric[k2] : 0.0;
  };
  for (int i = p.rect.i0 + 1; i <= p.rect.i1; ++i)
    for (int j = p.rect.j0 + 1; j <= p.rect.j1; ++j) {
      strip_metric = metric_of_strip(u_family ? i : j);
      emit(i - 1, j - 1, i, j - 1, i - 1, j);
      emit(i - 1, j, i, j - 1, i, j);
    }
  c.mesh.F.conservativeResize(f, 3);
  c.curve_error.conservativeResize(f);
  // A row collapsed onto a pole holds several grid points at one surface point. The development
  // gives them nearby but distinct flat points, and the fan of triangles around the pole would then
  // zigzag over itself (an overlap, however small). They are one point of the surface, so they are
  // one flat point of the chart: the mean of theirs. Only runs of neighbours are merged, so the two
  // sides of a periodic seam inside a piece stay apart.
  const std::vector<int> run = pole_runs(g, p.rect);  // same local order as P
  std::vector<int> uv_row(static_cast<size_t>(n));
  int rows = 0;
  for (int l = 0; l < n; ++l) {
    const int first = run[static_cast<size_t>(l)];
    uv_row[static_cast<size_t>(l)] = first == l ? rows++ : uv_row[static_cast<size_t>(first)];
  }
  if (rows == n) {
    c.mesh.UV = p.P;
    c.mesh.FUV = c.mesh.F;
  } else {
    c.mesh.UV = MatrixX2d::Zero(rows, 2);
    Eigen::VectorXd count = Eigen::VectorXd::Zero(rows);
    for (int l = 0; l < n; ++l) {
      c.mesh.UV.row(uv_row[static_cast<size_t>(l)]) += p.P.row(l);
      count[uv_row[static_cast<size_t>(l)]] += 1;
    }
    for (int r = 0; r < rows; ++r) c.mesh.UV.row(r) /= count[r];
    c.mesh.FUV.resize(f, 3);
    for (Eigen::Index t = 0; t < f; ++t)
      for (int k = 0; k < 3; ++k) c.mesh.FUV(t, k) = uv_row[static_cast<size_t>(c.mesh.F(t, k))];
  }

  ChartFigures& fig = c.figures;
  fig.method = method;
  fig.initial_curve = p.curve;
  {  // the initial curve C_I. (u = I, along j) or C_.J (v = J, along i), clipped to the rectangle
    const bool along_j = p.curve.family == InitialCurve::Family::U;
    const int lo = along_j ? p.rect.j0 : p.rect.i0, hi = along_j ? p.rect.j1 : p.rect.i1;
    const int from = std::max(lo, p.curve.from), to = p.curve.to < 0 ? hi : std::min(hi, p.curve.to);
    const int across_lo = along_j ? p.rect.i0 : p.rect.j0, across_hi = along_j ? p.rect.i1 : p.rect.j1;
    if (from < to && p.curve.index >= across_lo && p.curve.index <= across_hi) {
      const Eigen::Vector2d a = along_j ? p.p(p.curve.index, from) : p.p(from, p.curve.index);
      const Eigen::Vector2d b = along_j ? p.p(p.curve.index, to) : p.p(to, p.curve.index);
      if ((b - a).norm() > 0) fig.curve_direction = (b - a).normalized();
    }
  }
  copy_piece_outcome(p, fig);
  fig.i0 = p.rect.i0;
  fig.i1 = p.rect.i1;
  fig.j0 = p.rect.j0;
  fig.j1 = p.rect.j1;
  fig.dispersion = p.dispersion;
  fig.curve_dispersion = p.curve_dispersion;
  c.faces_id = IdentityHash().add(grid_id).add(p.rect.i0).add(p.rect.i1).add(p.rect.j0).add(p.rect.j1).value();
  c.id = IdentityHash()
             .add(c.faces_id)
             .add(method)
             .add(options_id)
             .add(static_cast<int>(p.curve.family))
             .add(p.curve.index)
             .add(p.curve.from)
             .add(p.curve.to)
             .value();
  return c;
}

Flattening grid_flattening(const SampledGrid& g, const std::vector<GridPiece>& pieces, const std::string& method,
                           std::uint64_t options_id) {
  const Eigen::VectorXi weld = grid_weld_map(g);
  const std::uint64_t grid_id = grid_identity(g);
  std::vector<Chart> charts;
  charts.reserve(pieces.size());
  for (const GridPiece& p : pieces) charts.push_back(grid_chart(g, weld, p, method, options_id, grid_id));
  layout_charts(charts);
  MatrixX3d V(weld.maxCoeff() + 1, 3);
  for (int k = 0; k < weld.size(); ++k) V.row(weld[k]) = g.M.row(k);
  return assemble_flattening(method, V, std::move(charts), true);
}

}  // namespace unfurl
