#include "core/flatten/charts/check_flattening.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <unordered_set>

#include "core/geometry/cross2.h"
#include "core/geometry/overlapping_boxes.h"
#include "core/mesh/uv_outline.h"

namespace unfurl {

std::string Problem::text() const { return piece < 0 ? what : "piece " + std::to_string(piece) + ": " + what; }

const char* problem_kind_name(Problem::Kind kind) {
  switch (kind) {
    case Problem::Kind::Empty:
      return "empty";
    case Problem::Kind::NonFinite:
      return "non_finite";
    case Problem::Kind::Flipped:
      return "flipped";
    case Problem::Kind::Degenerate:
      return "degenerate";
    case Problem::Kind::SelfOverlap:
      return "self_overlap";
    case Problem::Kind::Overlap:
      return "overlap";
    case Problem::Kind::Diverged:
      return "diverged";
    case Problem::Kind::NotConverged:
      return "not_converged";
    case Problem::Kind::OverThreshold:
      return "over_threshold";
    case Problem::Kind::SeamsUnmatched:
      return "seams_unmatched";
  }
  return "unknown";
}

namespace {

struct Segment {
  Eigen::Vector2d a, b;
  int ia = 0, ib = 0;  // UV rows
  int chart = 0;
};

// The interiors of s and t cross at one point (touching at an end or running along each other does
// not count: outlines of a layout meet at shared corners only through shared UV rows).
bool cross_properly(const Segment& s, const Segment& t) {
  const double e = 1e-12 * (s.b - s.a).norm() * (t.b - t.a).norm();
  const double d1 = orient2(s.a, s.b, t.a), d2 = orient2(s.a, s.b, t.b);
  if (!((d1 > e && d2 < -e) || (d1 < -e && d2 > e))) return false;
  const double d3 = orient2(t.a, t.b, s.a), d4 = orient2(t.a, t.b, s.b);
  return (d3 > e && d4 < -e) || (d3 < -e && d4 > e);
}

// Every pair (i < j) of segments whose interiors cross, found through a uniform grid of cells about
// the mean segment length, so the cost follows the outline's size, not its square.
std::vector<std::pair<int, int>> crossing_pairs(const std::vector<Segment>& segs) {
  std::vector<std::pair<int, int>> out;
  if (segs.size() < 2) return out;
  Eigen::AlignedBox2d box;
  double len = 0;
  for (const Segment& s : segs) {
    box.extend(s.a);
    box.extend(s.b);
    len += (s.b - s.a).norm();
  }
  const double n = static_cast<double>(segs.size());
  const Eigen::Vector2d size = box.sizes();
  double h = std::max(2 * len / n, 1e-300);
  // At most about 4 cells per segment.
  while ((size.x() / h + 1) * (size.y() / h + 1) > 4 * n + 16) h *= 2;
  const long nx = static_cast<long>(size.x() / h) + 1, ny = static_cast<long>(size.y() / h) + 1;
  std::vector<std::vector<int>> cells(static_cast<size_t>(nx * ny));
  auto cell_of = [&](double v, double lo, long cap) {
    return std::clamp(static_cast<long>((v - lo) / h), 0L, cap - 1);
  };
  for (size_t k = 0; k < segs.size(); ++k) {
    const Segment& s = segs[k];
    const long x0 = cell_of(std::min(s.a.x(), s.b.x()), box.min().x(), nx);
    const long x1 = cell_of(std::max(s.a.x(), s.b.x()), box.min().x(), nx);
    const long y0 = cell_of(std::min(s.a.y(), s.b.y()), box.min().y(), ny);
    const long y1 = cell_of(std::max(s.a.y(), s.b.y()), box.min().y(), ny);
    for (long y = y0; y <= y1; ++y)
      for (long x = x0; x <= x1; ++x) cells[static_cast<size_t>(y * nx + x)].push_back(static_cast<int>(k));
  }
  std::unordered_set<long long> seen;
  for (const std::vector<int>& c : cells)
    for (size_t p = 0; p < c.size(); ++p)
      for (size_t q = p + 1; q < c.size(); ++q) {
        const Segment &s = segs[static_cast<size_t>(c[p])], &t = segs[static_cast<size_t>(c[q])];
        if (s.ia == t.ia || s.ia == t.ib || s.ib == t.ia || s.ib == t.ib) continue;  // neighbours on the outline
        if (!cross_properly(s, t)) continue;
        const int i = std::min(c[p], c[q]), j = std::max(c[p], c[q]);
        if (seen.insert(static_cast<long long>(i) * static_cast<long long>(segs.size()) + j).second)
          out.emplace_back(i, j);
      }
  return out;
}

// Even-odd rule: p inside the region bounded by the segments.
bool inside(const Eigen::Vector2d& p, const std::vector<const Segment*>& outline) {
  bool in = false;
  for (const Segment* s : outline)
    if ((s->a.y() > p.y()) != (s->b.y() > p.y())) {
      const double x = s->a.x() + (p.y() - s->a.y()) * (s->b.x() - s->a.x()) / (s->b.y() - s->a.y());
      if (x > p.x()) in = !in;
    }
  return in;
}

std::string plural(long long n, const std::string& word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

}  // namespace

std::vector<Problem> check_flattening(const Flattening& f, const CheckOptions& opts) {
  std::vector<Problem> out;
  const TriMesh m = assembled_mesh(f);
  const int nc = static_cast<int>(f.charts.size());
  if (nc == 0 || m.num_faces() == 0 || !m.has_uv()) {
    out.push_back({Problem::Kind::Empty, -1, 0, "the result has no triangles"});
    return out;
  }
  auto chart_of = [&](int t) { return f.piece.size() == m.num_faces() ? std::clamp(f.piece[t], 0, nc - 1) : 0; };

  // Triangles: non-finite corners, orientation and collapse against the surface area.
  std::vector<long long> nonfinite(static_cast<size_t>(nc), 0), flipped(nonfinite), degenerate(nonfinite),
      faces(nonfinite);
  std::vector<double> a2(static_cast<size_t>(m.num_faces()), 0), a3(a2);
  double flat_total = 0, surface_total = 0;
  std::vector<char> finite_uv(static_cast<size_t>(m.UV.rows()));
  for (Eigen::Index r = 0; r < m.UV.rows(); ++r) finite_uv[static_cast<size_t>(r)] = m.UV.row(r).allFinite();
  std::vector<int> uv_chart(static_cast<size_t>(m.UV.rows()), -1);
  for (int t = 0; t < m.num_faces(); ++t) {
    const int k = chart_of(t);
    ++faces[static_cast<size_t>(k)];
    bool finite = true;
    for (int c = 0; c < 3; ++c) {
      const int r = m.FUV(t, c);
      if (uv_chart[static_cast<size_t>(r)] < 0) {
        uv_chart[static_cast<size_t>(r)] = k;
        if (!finite_uv[static_cast<size_t>(r)]) ++nonfinite[static_cast<size_t>(k)];
      }
      finite = finite && finite_uv[static_cast<size_t>(r)];
    }
    const Eigen::Vector3d A = m.V.row(m.F(t, 0)), B = m.V.row(m.F(t, 1)), C = m.V.row(m.F(t, 2));
    a3[static_cast<size_t>(t)] = 0.5 * (B - A).cross(C - A).norm();
    if (!finite) {
      a2[static_cast<size_t>(t)] = std::nan("");
      continue;
    }
    const Eigen::Vector2d a = m.UV.row(m.FUV(t, 0)), b = m.UV.row(m.FUV(t, 1)), c = m.UV.row(m.FUV(t, 2));
    a2[static_cast<size_t>(t)] = 0.5 * orient2(a, b, c);
    flat_total += std::abs(a2[static_cast<size_t>(t)]);
    surface_total += a3[static_cast<size_t>(t)];
  }
  const double ratio = f.uv_scale_is_physical ? 1.0 : (surface_total > 0 ? flat_total / surface_total : 0.0);
  for (int t = 0; t < m.num_faces(); ++t) {
    const double s = a2[static_cast<size_t>(t)], A = a3[static_cast<size_t>(t)];
    if (!std::isfinite(s) || !(A > 0))
      continue;  // non-finite corners are counted above; zero-area input is the input's
    const size_t k = static_cast<size_t>(chart_of(t));
    if (std::abs(s) <= opts.degenerate_area_ratio * ratio * A || ratio == 0) {
      ++degenerate[k];
    } else if ((s < 0) != f.charts[k].placement.mirror) {
      ++flipped[k];  // a mirrored chart's triangles are clockwise in the layout
    }
  }

  // Outline crossings: within one piece (self-overlap) and between pieces (overlap in the layout).
  std::vector<Segment> segs;
  const MatrixX2i outline = uv_outline(m);
  segs.reserve(static_cast<size_t>(outline.rows()));
  for (Eigen::Index e = 0; e < outline.rows(); ++e) {
    const int ia = outline(e, 0), ib = outline(e, 1);
    if (!finite_uv[static_cast<size_t>(ia)] || !finite_uv[static_cast<size_t>(ib)]) continue;
    segs.push_back(
        {m.UV.row(ia).transpose(), m.UV.row(ib).transpose(), ia, ib, std::max(0, uv_chart[static_cast<size_t>(ia)])});
  }
  std::vector<long long> self_crossings(static_cast<size_t>(nc), 0);
  std::map<std::pair<int, int>, long long> pair_crossings;
  for (const auto& [i, j] : crossing_pairs(segs)) {
    const int ci = segs[static_cast<size_t>(i)].chart, cj = segs[static_cast<size_t>(j)].chart;
    if (ci == cj) {
      ++self_crossings[static_cast<size_t>(ci)];
    } else {
      ++pair_crossings[{std::min(ci, cj), std::max(ci, cj)}];
    }
  }
  // Pieces whose outlines do not cross can still lie one inside the other.
  std::vector<std::vector<const Segment*>> chart_outline(static_cast<size_t>(nc));
  std::vector<Eigen::AlignedBox2d> boxes(static_cast<size_t>(nc));
  for (const Segment& s : segs) {
    chart_outline[static_cast<size_t>(s.chart)].push_back(&s);
    boxes[static_cast<size_t>(s.chart)].extend(s.a);
    boxes[static_cast<size_t>(s.chart)].extend(s.b);
  }
  std::set<std::pair<int, int>> contained;
  for (const auto& [i, j] : overlapping_boxes(boxes)) {
    if (pair_crossings.count({i, j})) continue;
    const auto &oi = chart_outline[static_cast<size_t>(i)], &oj = chart_outline[static_cast<size_t>(j)];
    if (inside(oi.front()->a, oj) || inside(oj.front()->a, oi)) contained.insert({i, j});
  }

  // The list, piece by piece.
  for (int k = 0; k < nc; ++k) {
    const size_t K = static_cast<size_t>(k);
    const ChartFigures& fig = f.charts[K].figures;
    if (nonfinite[K] > 0)
      out.push_back({Problem::Kind::NonFinite, k, nonfinite[K], plural(nonfinite[K], "non-finite flat coordinate")});
    if (flipped[K] > 0) {
      std::string what = plural(flipped[K], "flipped triangle");
      if (flipped[K] + degenerate[K] == faces[K]) what += " (all of them: the piece is mirrored)";
      out.push_back({Problem::Kind::Flipped, k, flipped[K], what});
    }
    if (degenerate[K] > 0)
      out.push_back({Problem::Kind::Degenerate, k, degenerate[K],
                     plural(degenerate[K], "degenerate triangle") + " (collapsed to zero flat area)"});
    if (self_crossings[K] > 0)
      out.push_back({Problem::Kind::SelfOverlap, k, self_crossings[K],
                     "overlaps itself (" + plural(self_crossings[K], "outline crossing") + ")"});
    for (auto it = pair_crossings.lower_bound({k, 0}); it != pair_crossings.end() && it->first.first == k; ++it)
      out.push_back({Problem::Kind::Overlap, k, it->second,
                     "overlaps piece " + std::to_string(it->first.second) + " in the layout (" +
                         plural(it->second, "outline crossing") + ")"});
    for (auto it = contained.lower_bound({k, 0}); it != contained.end() && it->first == k; ++it)
      out.push_back({Problem::Kind::Overlap, k, 1,
                     "overlaps piece " + std::to_string(it->second) + " in the layout (one lies inside the other)"});
    if (fig.diverged) {
      out.push_back(
          {Problem::Kind::Diverged, k, fig.iterations,
           "relaxation diverged at iteration " + std::to_string(fig.iterations) + " (its best iterate was kept)"});
    } else if (!fig.converged) {
      out.push_back({Problem::Kind::NotConverged, k, fig.iterations,
                     "stopped after " + plural(fig.iterations, "iteration") + " without meeting its stopping rule"});
    }
    if (fig.over_threshold)
      out.push_back({Problem::Kind::OverThreshold, k, 1,
                     "no strip met the threshold: one strip was kept above it (" + fig.metric + ")"});
    if (fig.matched_distortion > fig.max_distortion) {
      char line[200];
      std::snprintf(line, sizeof line,
                    "mean isometric distortion %.4f after --match-seams, above --max-distortion %.4f (matching the "
                    "seams moved distortion into the piece)",
                    fig.matched_distortion, fig.max_distortion);
      out.push_back({Problem::Kind::OverThreshold, k, 1, line});
    }
    if (fig.seam_match == ChartFigures::SeamMatch::Partial || fig.seam_match == ChartFigures::SeamMatch::Kept) {
      char line[260];
      if (fig.seam_match == ChartFigures::SeamMatch::Partial) {
        std::snprintf(line, sizeof line,
                      "seams matched partly (--match-seams): fully matched the piece folds, so %.0f%% of the "
                      "re-solve was taken; a seam is still %.3g mm (%.2g%% of its 3D length) off its matched length",
                      100 * fig.seam_match_step, fig.seam_mismatch_mm, 100 * fig.seam_mismatch_rel);
      } else {
        std::snprintf(line, sizeof line,
                      "seams not matched (--match-seams): no fold-free share of the re-solve, so the method's "
                      "piece is kept; a seam is %.3g mm (%.2g%% of its 3D length) off its matched length",
                      fig.seam_mismatch_mm, 100 * fig.seam_mismatch_rel);
      }
      out.push_back({Problem::Kind::SeamsUnmatched, k, 1, line});
    }
  }
  return out;
}

}  // namespace unfurl
