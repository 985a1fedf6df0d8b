#include "core/flatten/charts/match_seams.h"

#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <tuple>
#include <unordered_map>

#include "core/error.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/charts/identity.h"
#include "core/flatten/charts/layout_charts.h"
#include "core/flatten/energy/local_global.h"
#include "core/flatten/mesh/arap.h"

namespace unfurl {

namespace {

// An outline side of a chart on a seam: UV rows a, b and its 3D length.
struct SeamSide {
  int a = 0, b = 0;
  double length3d = 0;
};

std::uint64_t pair_key(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(std::min(a, b))) << 32) |
         static_cast<std::uint32_t>(std::max(a, b));
}

// The seam sides of every chart: the outline sides (UV sides of one face) whose surface edge is on
// two or more outline sides of the flattening.
std::vector<std::vector<SeamSide>> seam_sides(const Flattening& f) {
  struct Ref {
    int chart, a, b;
    double length3d;
  };
  std::unordered_map<std::uint64_t, std::vector<Ref>> by_edge;
  for (size_t c = 0; c < f.charts.size(); ++c) {
    const TriMesh& m = f.charts[c].mesh;
    if (m.FUV.rows() != m.F.rows()) continue;
    std::unordered_map<std::uint64_t, int> uses;
    for (int t = 0; t < m.num_faces(); ++t)
      for (int k = 0; k < 3; ++k) ++uses[pair_key(m.FUV(t, k), m.FUV(t, (k + 1) % 3))];
    for (int t = 0; t < m.num_faces(); ++t)
      for (int k = 0; k < 3; ++k) {
        const int k1 = (k + 1) % 3;
        if (uses[pair_key(m.FUV(t, k), m.FUV(t, k1))] != 1) continue;
        const int sa = f.charts[c].source_vertex[static_cast<size_t>(m.F(t, k))];
        const int sb = f.charts[c].source_vertex[static_cast<size_t>(m.F(t, k1))];
        if (sa == sb) continue;
        by_edge[pair_key(sa, sb)].push_back(
            {static_cast<int>(c), m.FUV(t, k), m.FUV(t, k1), (m.V.row(m.F(t, k)) - m.V.row(m.F(t, k1))).norm()});
      }
  }
  std::vector<std::vector<SeamSide>> out(f.charts.size());
  for (const auto& [key, refs] : by_edge)
    if (refs.size() >= 2)
      for (const Ref& r : refs) out[static_cast<size_t>(r.chart)].push_back({r.a, r.b, r.length3d});
  for (auto& v : out)  // a stable order, whatever the hash map's
    std::sort(v.begin(), v.end(), [](const SeamSide& x, const SeamSide& y) { return std::tie(x.a, x.b) < std::tie(y.a, y.b); });
  return out;
}

SeamFigures seam_figures(const Flattening& f, const std::vector<std::vector<SeamSide>>& sides) {
  SeamFigures s;
  for (size_t c = 0; c < f.charts.size(); ++c) {
    const MatrixX2d& UV = f.charts[c].mesh.UV;
    for (const SeamSide& e : sides[c]) {
      const double err = std::abs((UV.row(e.a) - UV.row(e.b)).norm() - e.length3d);
      ++s.seam_sides;
      s.max_side_error_mm = std::max(s.max_side_error_mm, err);
      if (e.length3d > 0) s.max_side_error_rel = std::max(s.max_side_error_rel, err / e.length3d);
    }
  }
  if (!f.charts.empty()) {
    const DistortionSummary d = summarize_distortion(assembled_mesh(f));
    s.area = d.area;
    s.conformal = d.conformal;
    s.isometric = d.isometric;
  }
  return s;
}

// Counts of what may not get worse: flipped, degenerate, self-overlapping, non-finite.
std::array<long long, 4> fold_counts(const TriMesh& m) {
  std::array<long long, 4> n{};
  for (const Problem& p : check_flattening(single_chart_flattening("piece", m, true))) {
    if (p.kind == Problem::Kind::Flipped) n[0] += p.count;
    if (p.kind == Problem::Kind::Degenerate) n[1] += p.count;
    if (p.kind == Problem::Kind::SelfOverlap) n[2] += std::max(1LL, p.count);
    if (p.kind == Problem::Kind::NonFinite || p.kind == Problem::Kind::Empty) n[3] += std::max(1LL, p.count);
  }
  return n;
}

// The rotation angle best taking the rows of A onto those of B (both centred), Procrustes in 2D.
double fitted_rotation(const MatrixX2d& A, const MatrixX2d& B) {
  const Eigen::RowVector2d ca = A.colwise().mean(), cb = B.colwise().mean();
  Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
  for (Eigen::Index i = 0; i < A.rows(); ++i) S += (A.row(i) - ca).transpose() * (B.row(i) - cb);
  return std::atan2(S(0, 1) - S(1, 0), S(0, 0) + S(1, 1));
}

struct Resolved {
  MatrixX2d UV;
  int iterations = 0;
  bool converged = true;
  bool ok = false;
};

Resolved resolve_chart(const Chart& c, const std::vector<SeamSide>& sides, const SeamMatchOptions& o) {
  Resolved r;
  const TriMesh& m = c.mesh;
  const int n = static_cast<int>(m.UV.rows());
  double area = 0;
  LocalGlobalTerms terms = arap_terms(m, m.FUV, &area);
  if (terms.num_terms() == 0) return r;
  double mean_w = 0;
  for (double w : terms.w) mean_w += std::abs(w);
  mean_w /= terms.num_terms();
  const double W = o.weight * mean_w;
  for (const SeamSide& s : sides) {
    terms.a.push_back(s.a);
    terms.b.push_back(s.b);
    terms.w.push_back(W);
    terms.e.emplace_back(s.length3d, 0.0);
    terms.group_start.push_back(terms.num_terms());
  }
  // Unknowns: every UV row in a term but one, held where the method put it.
  std::vector<bool> free(static_cast<size_t>(n), false);
  for (int t = 0; t < terms.num_terms(); ++t)
    free[static_cast<size_t>(terms.a[static_cast<size_t>(t)])] = free[static_cast<size_t>(terms.b[static_cast<size_t>(t)])] = true;
  free[static_cast<size_t>(terms.a.front())] = false;
  const LocalGlobalSolver solver(std::move(terms), n, free);
  if (!solver.factored()) return r;  // a chart in several parts: kept as it is
  LocalGlobalOptions lg;
  lg.max_iterations = o.max_iterations;
  lg.energy_tolerance = o.energy_tolerance;
  lg.energy_floor = 2e-24 * std::max(area, 1e-300);
  LocalGlobalResult lr = solver.solve(m.UV, lg);
  if (lr.stop == LocalGlobalResult::Stop::SolveFailed || lr.stop == LocalGlobalResult::Stop::NonFinite) return r;
  r.UV = std::move(lr.U);
  r.iterations = lr.iterations;
  r.converged = lr.converged();
  r.ok = true;
  return r;
}

}  // namespace

Flattening match_seams(const Flattening& f, const SeamMatchOptions& o) {
  if (!f.uv_scale_is_physical)
    throw InvalidInput(error_message("--match-seams", "the flat coordinates of " + f.method +
                                                          " are not lengths in mm, so seams have no length to match"));
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<std::vector<SeamSide>> sides = seam_sides(f);
  SeamMatchReport rep;
  rep.before = seam_figures(f, sides);
  std::vector<Chart> charts = f.charts;
  for (size_t k = 0; k < charts.size(); ++k) {
    if (sides[k].empty()) continue;
    Chart& c = charts[k];
    Resolved r = resolve_chart(c, sides[k], o);
    TriMesh trial;
    if (r.ok) {
      trial = c.mesh;
      trial.UV = r.UV;
    }
    if (!r.ok || [&] {
          const auto before = fold_counts(c.mesh), after = fold_counts(trial);
          for (size_t i = 0; i < before.size(); ++i)
            if (after[i] > before[i]) return true;
          return false;
        }()) {
      rep.kept.push_back(static_cast<int>(k));
      c.figures.notes.push_back(
          r.ok ? "seams not matched: re-solved with its seams at their 3D lengths it folds or overlaps itself, so the "
                 "method's flat coordinates are kept"
               : "seams not matched: the re-solve could not be factored or solved, so the method's flat coordinates "
                 "are kept");
      continue;
    }
    rep.iterations = std::max(rep.iterations, r.iterations);
    rep.converged = rep.converged && r.converged;
    // The initial curve's chord turns with the chart (the pattern's grain line).
    const double turn = fitted_rotation(c.mesh.UV, r.UV);
    c.figures.curve_direction = Eigen::Rotation2Dd(turn) * c.figures.curve_direction;
    c.mesh.UV = std::move(r.UV);
    std::vector<int> ids;
    for (const SeamSide& s : sides[k]) ids.insert(ids.end(), {s.a, s.b});
    c.id = IdentityHash().add(c.id).add(std::string("match-seams")).add(o.weight).add(ids).value();
  }
  layout_charts(charts);
  Flattening out = assemble_flattening(f.method, f.source_V, std::move(charts), f.uv_scale_is_physical, f.notes);
  rep.after = seam_figures(out, sides);
  rep.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  char line[320];
  std::snprintf(line, sizeof line,
                "seams matched: %d seam sides, largest |flat - 3D| %.3g -> %.3g mm; isometric distortion mean %.4f -> "
                "%.4f, max %.4f -> %.4f; %d local/global iterations at most%s",
                rep.after.seam_sides, rep.before.max_side_error_mm, rep.after.max_side_error_mm,
                rep.before.isometric.mean, rep.after.isometric.mean, rep.before.isometric.max, rep.after.isometric.max,
                rep.iterations, rep.converged ? "" : " (iteration limit reached)");
  out.notes.push_back(line);
  out.seam_match = std::move(rep);
  return out;
}

}  // namespace unfurl
