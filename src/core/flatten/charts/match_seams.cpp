#include "core/flatten/charts/match_seams.h"

#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "core/error.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/charts/identity.h"
#include "core/flatten/charts/layout_charts.h"
#include "core/flatten/energy/flip_free_lbfgs.h"
#include "core/flatten/energy/flip_free_step.h"
#include "core/flatten/energy/local_global.h"
#include "core/flatten/mesh/arap.h"

namespace unfurl {

namespace {

// The seams of a flattening: every surface edge on two or more chart outline sides (UV sides of
// one face), its sides, and the seam (a run of such edges with the same charts on their sides,
// joined at shared vertices) it belongs to.
struct SeamSet {
  struct Side {
    int chart = 0, a = 0, b = 0;  // UV rows of the side in its chart
  };
  struct Edge {
    double length3d = 0;
    int seam = 0;
    std::vector<Side> sides;
  };
  std::vector<Edge> edges;
  int num_seams = 0;
};

std::uint64_t pair_key(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(std::min(a, b))) << 32) |
         static_cast<std::uint32_t>(std::max(a, b));
}

SeamSet seam_set(const Flattening& f) {
  std::map<std::uint64_t, SeamSet::Edge> by_edge;  // ordered: a stable seam order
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
        SeamSet::Edge& e = by_edge[pair_key(sa, sb)];
        e.length3d = (m.V.row(m.F(t, k)) - m.V.row(m.F(t, k1))).norm();
        e.sides.push_back({static_cast<int>(c), m.FUV(t, k), m.FUV(t, k1)});
      }
  }
  SeamSet out;
  std::vector<std::uint64_t> keys;
  std::vector<std::vector<int>> charts_of;  // sorted charts on the sides of each edge
  for (auto& [key, e] : by_edge) {
    if (e.sides.size() < 2) continue;
    std::vector<int> cs;
    for (const SeamSet::Side& s : e.sides) cs.push_back(s.chart);
    std::sort(cs.begin(), cs.end());
    keys.push_back(key);
    charts_of.push_back(std::move(cs));
    out.edges.push_back(std::move(e));
  }
  // Seams: union of edges sharing a surface vertex and having the same charts on their sides.
  std::vector<int> parent(out.edges.size());
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  auto find = [&](int i) {
    while (parent[static_cast<size_t>(i)] != i)
      i = parent[static_cast<size_t>(i)] = parent[static_cast<size_t>(parent[static_cast<size_t>(i)])];
    return i;
  };
  std::unordered_map<std::uint32_t, std::vector<int>> at_vertex;
  for (size_t i = 0; i < keys.size(); ++i)
    for (std::uint32_t v : {static_cast<std::uint32_t>(keys[i] >> 32), static_cast<std::uint32_t>(keys[i])})
      at_vertex[v].push_back(static_cast<int>(i));
  for (const auto& [v, list] : at_vertex)
    for (size_t x = 0; x < list.size(); ++x)
      for (size_t y = x + 1; y < list.size(); ++y)
        if (charts_of[static_cast<size_t>(list[x])] == charts_of[static_cast<size_t>(list[y])])
          parent[static_cast<size_t>(find(list[x]))] = find(list[y]);
  std::unordered_map<int, int> seam_of_root;
  for (size_t i = 0; i < out.edges.size(); ++i) {
    const auto [it, added] = seam_of_root.try_emplace(find(static_cast<int>(i)), out.num_seams);
    out.num_seams += added;
    out.edges[i].seam = it->second;
  }
  return out;
}

double side_length(const Flattening& f, const SeamSet::Side& s) {
  const MatrixX2d& UV = f.charts[static_cast<size_t>(s.chart)].mesh.UV;
  return (UV.row(s.a) - UV.row(s.b)).norm();
}

// The flat length each side of every seam edge is held at: the mean of its sides' lengths in `f`,
// scaled on each seam so that the seam's flat length is its 3D length. The method's distribution of
// length along the seam is kept, the sides agree edge by edge (so arc lengths agree at every point),
// and the seam has its surface length.
std::vector<double> seam_targets(const Flattening& f, const SeamSet& set) {
  std::vector<double> mean(set.edges.size()), flat(static_cast<size_t>(set.num_seams)),
      l3d(static_cast<size_t>(set.num_seams));
  for (size_t i = 0; i < set.edges.size(); ++i) {
    const SeamSet::Edge& e = set.edges[i];
    for (const SeamSet::Side& s : e.sides) mean[i] += side_length(f, s);
    mean[i] /= static_cast<double>(e.sides.size());
    flat[static_cast<size_t>(e.seam)] += mean[i];
    l3d[static_cast<size_t>(e.seam)] += e.length3d;
  }
  std::vector<double> target(set.edges.size());
  for (size_t i = 0; i < set.edges.size(); ++i) {
    const size_t s = static_cast<size_t>(set.edges[i].seam);
    target[i] = flat[s] > 0 && std::isfinite(flat[s]) ? mean[i] * l3d[s] / flat[s] : set.edges[i].length3d;
  }
  return target;
}

// The seam sides of each chart with their targets (UV rows a, b and the flat length to hold).
struct HeldSide {
  int a = 0, b = 0;
  double length = 0;
  int seam = 0;
  double length3d = 0;
};

std::vector<std::vector<HeldSide>> held_sides(const SeamSet& set, const std::vector<double>& target, size_t charts) {
  std::vector<std::vector<HeldSide>> out(charts);
  for (size_t i = 0; i < set.edges.size(); ++i)
    for (const SeamSet::Side& s : set.edges[i].sides)
      out[static_cast<size_t>(s.chart)].push_back({s.a, s.b, target[i], set.edges[i].seam, set.edges[i].length3d});
  return out;
}

SeamFigures seam_figures(const Flattening& f, const SeamSet& set) {
  SeamFigures s;
  // Per seam: its 3D length and each side's flat length, a side being the seam edges' sides in one
  // chart where the charts on an edge differ (a seam between pieces). On a piece sewn to itself the
  // sides are not told apart: the sums of each edge's longest and shortest side bound them instead.
  const size_t ns = static_cast<size_t>(set.num_seams);
  std::vector<double> l3d(ns), hi(ns), lo(ns);
  std::vector<std::map<int, double>> side_sum(ns);
  std::vector<bool> self(ns, false);
  for (const SeamSet::Edge& e : set.edges) {
    const size_t k = static_cast<size_t>(e.seam);
    double emax = 0, emin = INFINITY;
    bool distinct = true;
    for (size_t x = 0; x < e.sides.size(); ++x) {
      const double l = side_length(f, e.sides[x]);
      emax = std::max(emax, l);
      emin = std::min(emin, l);
      for (size_t y = 0; y < x; ++y) distinct = distinct && e.sides[y].chart != e.sides[x].chart;
    }
    if (distinct) {
      for (const SeamSet::Side& x : e.sides) side_sum[k][x.chart] += side_length(f, x);
    } else {
      self[k] = true;
    }
    s.seam_sides += static_cast<int>(e.sides.size());
    l3d[k] += e.length3d;
    hi[k] += emax;
    lo[k] += emin;
  }
  for (size_t k = 0; k < ns; ++k) {
    double err = 0;
    if (self[k]) {
      err = std::max(std::abs(hi[k] - l3d[k]), std::abs(lo[k] - l3d[k]));
    } else {
      for (const auto& [chart, sum] : side_sum[k]) err = std::max(err, std::abs(sum - l3d[k]));
    }
    s.max_side_error_mm = std::max(s.max_side_error_mm, err);
    if (l3d[k] > 0) s.max_side_error_rel = std::max(s.max_side_error_rel, err / l3d[k]);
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

// The worst relative miss | l_s* - |u_a - u_b| | / l_s* of the sides of one chart.
double worst_miss(const MatrixX2d& U, const std::vector<HeldSide>& sides) {
  double worst = 0;
  for (const HeldSide& s : sides)
    worst = std::max(worst, std::abs(s.length - (U.row(s.a) - U.row(s.b)).norm()) / std::max(s.length, 1e-300));
  return worst;
}

// The largest | sum of a chart's sides on a seam - sum of their targets | over its seams, mm and over
// the seam's 3D length (those sides' 3D lengths).
std::pair<double, double> seam_mismatch(const MatrixX2d& U, const std::vector<HeldSide>& sides) {
  std::map<int, std::array<double, 3>> per_seam;  // flat, target, 3D
  for (const HeldSide& s : sides) {
    std::array<double, 3>& x = per_seam[s.seam];
    x[0] += (U.row(s.a) - U.row(s.b)).norm();
    x[1] += s.length;
    x[2] += s.length3d;
  }
  double mm = 0, rel = 0;
  for (const auto& [seam, x] : per_seam) {
    const double e = std::abs(x[0] - x[1]);
    mm = std::max(mm, e);
    if (x[2] > 0) rel = std::max(rel, e / x[2]);
  }
  return {mm, rel};
}

struct Resolved {
  MatrixX2d UV;
  LocalGlobalTerms terms;  // the chart's terms with the last round's targets
  int n_tri = 0;           // terms before the seam sides'
  double area = 0;
  int iterations = 0;
  bool converged = true;
  bool ok = false;
};

// Moves the seam sides' targets of `terms` by what U missed (l_s += l_s* - |u_a - u_b|); returns the worst
// relative miss.
double move_targets(LocalGlobalTerms& terms, int n_tri, const MatrixX2d& U, const std::vector<HeldSide>& sides) {
  double worst = 0;
  for (size_t k = 0; k < sides.size(); ++k) {
    const HeldSide& s = sides[k];
    const double miss = s.length - (U.row(s.a) - U.row(s.b)).norm();
    worst = std::max(worst, std::abs(miss) / std::max(s.length, 1e-300));
    terms.e[static_cast<size_t>(n_tri) + k].x() += miss;
  }
  return worst;
}

Resolved resolve_chart(const Chart& c, const std::vector<HeldSide>& sides, const SeamMatchOptions& o) {
  Resolved r;
  const TriMesh& m = c.mesh;
  const int n = static_cast<int>(m.UV.rows());
  LocalGlobalTerms terms = arap_terms(m, m.FUV, &r.area);
  if (terms.num_terms() == 0) return r;
  double mean_w = 0;
  for (double w : terms.w) mean_w += std::abs(w);
  mean_w /= terms.num_terms();
  const double W = o.weight * mean_w;
  r.n_tri = terms.num_terms();
  for (const HeldSide& s : sides) {
    terms.a.push_back(s.a);
    terms.b.push_back(s.b);
    terms.w.push_back(W);
    terms.e.emplace_back(s.length, 0.0);
    terms.group_start.push_back(terms.num_terms());
  }
  // Unknowns: every UV row in a term but one, held where the method put it.
  std::vector<bool> free(static_cast<size_t>(n), false);
  for (int t = 0; t < terms.num_terms(); ++t)
    free[static_cast<size_t>(terms.a[static_cast<size_t>(t)])] =
        free[static_cast<size_t>(terms.b[static_cast<size_t>(t)])] = true;
  free[static_cast<size_t>(terms.a.front())] = false;
  LocalGlobalOptions lg;
  lg.max_iterations = o.max_iterations;
  lg.energy_floor = 2e-24 * std::max(r.area, 1e-300);
  MatrixX2d U = m.UV;
  // The Laplacian depends on the weights only, the targets are the right-hand side: factored once,
  // each round only moves the seam sides' targets (set_targets).
  LocalGlobalSolver solver(terms, n, free);
  if (!solver.factored()) return r;  // a chart in several parts: kept as it is
  double miss = worst_miss(U, sides);
  for (int round = 0; round < std::max(1, o.rounds); ++round) {
    if (round > 0) solver.set_targets(terms.e);
    lg.energy_tolerance = o.round_tolerance > 0 ? std::clamp(o.round_tolerance * miss * miss, o.energy_tolerance,
                                                             std::max(o.energy_tolerance, 1e-4))
                                                : o.energy_tolerance;
    LocalGlobalResult lr = solver.solve(U, lg);
    if (lr.stop == LocalGlobalResult::Stop::SolveFailed || lr.stop == LocalGlobalResult::Stop::NonFinite) return r;
    U = std::move(lr.U);
    r.iterations += lr.iterations;
    r.converged = r.converged && lr.converged();
    miss = move_targets(terms, r.n_tri, U, sides);
    if (miss <= o.tolerance) break;
  }
  r.UV = std::move(U);
  r.terms = std::move(terms);
  r.ok = true;
  return r;
}

// Whether `after` has more of any fold count than `before`.
bool folds_more(const std::array<long long, 4>& before, const std::array<long long, 4>& after) {
  for (size_t i = 0; i < before.size(); ++i)
    if (after[i] > before[i]) return true;
  return false;
}

// E of the chart's terms and its gradient, 2 sum_t w_t (u_a - u_b - R_g e_t) at a and minus that at
// b, with each group's best rotation (the local step; E is stationary in R there).
double terms_energy(const LocalGlobalTerms& terms, const MatrixX2d& U, MatrixX2d& grad) {
  std::vector<Eigen::Matrix2d> R;
  const double E = local_global_energy(terms, U, &R);
  grad.setZero(U.rows(), 2);
  for (int g = 0; g < terms.num_groups(); ++g)
    for (int t = terms.group_start[static_cast<size_t>(g)]; t < terms.group_start[static_cast<size_t>(g) + 1]; ++t) {
      const size_t k = static_cast<size_t>(t);
      const Eigen::RowVector2d d =
          2 * terms.w[k] *
          (U.row(terms.a[k]) - U.row(terms.b[k]) - (R[static_cast<size_t>(g)] * terms.e[k]).transpose());
      grad.row(terms.a[k]) += d;
      grad.row(terms.b[k]) -= d;
    }
  return E;
}

struct FoldFree {
  MatrixX2d UV;
  double step = 0;  // share of the local/global re-solve taken before the flip-free one
  int iterations = 0;
  bool converged = true;
};

// A chart whose local/global re-solve `r` folds it: the largest fold-free share of r (match_seams.h),
// then the flip-free L-BFGS on the same energy with the same rounds, from there. Never folds more
// than the method's chart (`before`): what fails that check is not taken.
FoldFree fold_free_resolve(const TriMesh& m, Resolved r, const std::vector<HeldSide>& sides,
                           const std::array<long long, 4>& before, const SeamMatchOptions& o) {
  FoldFree out;
  const MatrixX2d& U0 = m.UV;
  // The re-solve turned and moved onto the method's frame (Procrustes), so the share is a deformation.
  const double turn = fitted_rotation(U0, r.UV);
  const Eigen::RowVector2d c0 = U0.colwise().mean(), c1 = r.UV.colwise().mean();
  const Eigen::Matrix2d back = Eigen::Rotation2Dd(-turn).toRotationMatrix();
  const MatrixX2d dU = ((r.UV.rowwise() - c1) * back.transpose()).rowwise() + c0 - U0;
  double s = std::min(1.0, 0.9 * max_step_keeping_positive(m.FUV, U0, dU));
  TriMesh trial = m;
  for (int k = 0; k < 40 && s > 0; ++k, s *= 0.5) {
    trial.UV = U0 + s * dU;
    if (!folds_more(before, fold_counts(trial))) break;
    if (s < 1e-6) s = 0;
  }
  out.step = std::max(0.0, s);
  out.UV = out.step > 0 ? trial.UV : U0;
  // The flip-free minimisation needs every triangle positive at its start.
  const Eigen::Index nf = m.FUV.rows();
  for (Eigen::Index t = 0; t < nf; ++t) {
    const Eigen::RowVector2d a = out.UV.row(m.FUV(t, 0)), b = out.UV.row(m.FUV(t, 1)), c = out.UV.row(m.FUV(t, 2));
    if (!((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x() > 0)) return out;
  }
  FlipFreeLbfgsOptions lo;
  lo.max_iterations = o.fold_free_iterations;
  lo.energy_floor = 2e-24 * std::max(r.area, 1e-300);
  MatrixX2d U = out.UV;
  double miss = worst_miss(U, sides);
  for (int round = 0; round < std::max(1, o.rounds); ++round) {
    lo.tolerance = o.round_tolerance > 0 ? std::clamp(o.round_tolerance * miss * miss, o.energy_tolerance,
                                                      std::max(o.energy_tolerance, 1e-4))
                                         : o.energy_tolerance;
    const LocalGlobalTerms& terms = r.terms;
    const FlipFreeMinimiserResult res = minimise_flip_free(
        [&terms](const MatrixX2d& X, MatrixX2d& grad) { return terms_energy(terms, X, grad); }, m.FUV, U, lo);
    if (!res.U.allFinite()) break;
    U = res.U;
    out.iterations += res.iterations;
    out.converged = out.converged && res.converged();
    miss = move_targets(r.terms, r.n_tri, U, sides);
    if (miss <= o.tolerance) break;
  }
  trial.UV = U;
  if (!folds_more(before, fold_counts(trial))) out.UV = std::move(U);
  return out;
}

}  // namespace

Flattening match_seams(const Flattening& f, const SeamMatchOptions& o) {
  if (!f.uv_scale_is_physical)
    throw InvalidInput(error_message("--match-seams", "the flat coordinates of " + f.method +
                                                          " are not lengths in mm, so seams have no length to match"));
  const auto t0 = std::chrono::steady_clock::now();
  const SeamSet set = seam_set(f);
  const std::vector<std::vector<HeldSide>> sides = held_sides(set, seam_targets(f, set), f.charts.size());
  SeamMatchReport rep;
  rep.before = seam_figures(f, set);
  std::vector<Chart> charts = f.charts;
  for (size_t k = 0; k < charts.size(); ++k) {
    if (sides[k].empty()) continue;
    Chart& c = charts[k];
    ChartFigures& fig = c.figures;
    Resolved r = resolve_chart(c, sides[k], o);
    MatrixX2d UV;
    fig.seam_match_step = 0;
    if (r.ok) {
      TriMesh trial = c.mesh;
      trial.UV = r.UV;
      const auto before = fold_counts(c.mesh);
      rep.iterations = std::max(rep.iterations, r.iterations);
      rep.converged = rep.converged && r.converged;
      if (!folds_more(before, fold_counts(trial))) {
        UV = std::move(r.UV);
        fig.seam_match_step = 1;
      } else {
        FoldFree ff = fold_free_resolve(c.mesh, std::move(r), sides[k], before, o);
        rep.fold_free.push_back(static_cast<int>(k));
        rep.iterations = std::max(rep.iterations, ff.iterations);
        rep.converged = rep.converged && ff.converged;
        fig.seam_match_step = ff.step;
        char line[200];
        std::snprintf(line, sizeof line,
                      "seams matched without folding: the local/global re-solve folds the piece, so %.0f%% of it "
                      "was taken and a flip-free re-solve went on from there (%d iterations)",
                      100 * ff.step, ff.iterations);
        fig.notes.push_back(line);
        if ((ff.UV - c.mesh.UV).cwiseAbs().maxCoeff() > 0) UV = std::move(ff.UV);
      }
    } else {
      fig.notes.push_back(
          "seams not matched: the re-solve could not be factored or solved, so the method's flat coordinates are "
          "kept");
    }
    const auto [mm, rel] = seam_mismatch(UV.rows() > 0 ? UV : c.mesh.UV, sides[k]);
    fig.seam_mismatch_mm = mm;
    fig.seam_mismatch_rel = rel;
    const bool goal = mm <= o.goal_mm && rel <= o.goal_rel;
    if (UV.rows() == 0) {
      fig.seam_match = goal ? ChartFigures::SeamMatch::Matched : ChartFigures::SeamMatch::Kept;
      if (!goal) rep.kept.push_back(static_cast<int>(k));
      continue;
    }
    fig.seam_match = goal ? ChartFigures::SeamMatch::Matched : ChartFigures::SeamMatch::Partial;
    if (!goal) rep.partial.push_back(static_cast<int>(k));
    TriMesh matched = c.mesh;
    matched.UV = UV;
    // An automatic piece was cut under --max-distortion: matching may have moved it above.
    if (std::isfinite(fig.max_distortion)) {
      const double after = summarize_distortion(matched).isometric.mean;
      if (after > fig.max_distortion) {
        fig.matched_distortion = after;
        rep.over_max_distortion.push_back(static_cast<int>(k));
      }
    }
    // The initial curve's chord turns with the chart (the pattern's grain line).
    const double turn = fitted_rotation(c.mesh.UV, UV);
    fig.curve_direction = Eigen::Rotation2Dd(turn) * fig.curve_direction;
    c.mesh.UV = std::move(UV);
    std::vector<int> ids;
    for (const HeldSide& s : sides[k]) ids.insert(ids.end(), {s.a, s.b});
    c.id = IdentityHash().add(c.id).add(std::string("match-seams")).add(o.weight).add(ids).value();
  }
  layout_charts(charts);
  Flattening out = assemble_flattening(f.method, f.source_V, std::move(charts), f.uv_scale_is_physical, f.notes);
  rep.after = seam_figures(out, set);
  rep.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  char line[400];
  std::snprintf(line, sizeof line,
                "seams matched: %d seams, %d sides, largest |flat - 3D| of a seam side %.3g -> %.3g mm; isometric "
                "distortion mean %.4f -> "
                "%.4f, max %.4f -> %.4f; %d iterations at most%s; %zu pieces re-solved fold-free, %zu partly "
                "matched, %zu kept",
                set.num_seams, rep.after.seam_sides, rep.before.max_side_error_mm, rep.after.max_side_error_mm,
                rep.before.isometric.mean, rep.after.isometric.mean, rep.before.isometric.max, rep.after.isometric.max,
                rep.iterations, rep.converged ? "" : " (iteration limit reached)", rep.fold_free.size(),
                rep.partial.size(), rep.kept.size());
  out.notes.push_back(line);
  out.seam_match = std::move(rep);
  return out;
}

}  // namespace unfurl
