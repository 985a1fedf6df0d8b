#include "core/pattern/pattern_seams.h"

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

namespace unfurl {

namespace {
struct Side {
  int piece = 0, loop = 0, i = 0;  // loop side from point i to point i + 1
  auto key() const { return std::tie(piece, loop, i); }
  bool operator<(const Side& o) const { return key() < o.key(); }
  bool operator==(const Side& o) const { return key() == o.key(); }
};
}  // namespace

double polyline_length(const OutlineLoop& loop, const std::vector<int>& idx) {
  double l = 0;
  for (size_t k = 1; k < idx.size(); ++k) l += (loop.P.row(idx[k]) - loop.P.row(idx[k - 1])).norm();
  return l;
}

std::vector<PatternSeam> pattern_seams(const std::vector<std::vector<OutlineLoop>>& outlines) {
  std::map<std::pair<int, int>, std::vector<Side>> by_edge;  // undirected surface edge -> loop sides on it
  for (size_t p = 0; p < outlines.size(); ++p)
    for (size_t l = 0; l < outlines[p].size(); ++l) {
      const OutlineLoop& L = outlines[p][l];
      const int n = static_cast<int>(L.source.size());
      for (int i = 0; i < n; ++i) {
        const int a = L.source[static_cast<size_t>(i)], b = L.source[static_cast<size_t>((i + 1) % n)];
        if (a != b) by_edge[{std::min(a, b), std::max(a, b)}].push_back({static_cast<int>(p), static_cast<int>(l), i});
      }
    }
  auto size_of = [&](const Side& s) { return static_cast<int>(outlines[static_cast<size_t>(s.piece)][static_cast<size_t>(s.loop)].source.size()); };
  auto src = [&](const Side& s, int offset) {
    const auto& L = outlines[static_cast<size_t>(s.piece)][static_cast<size_t>(s.loop)];
    const int n = static_cast<int>(L.source.size());
    return L.source[static_cast<size_t>(((s.i + offset) % n + n) % n)];
  };
  // The other side on the same surface edge, when exactly two sides are on it.
  auto partner = [&](const Side& s, Side& out) {
    const int a = src(s, 0), b = src(s, 1);
    const auto it = by_edge.find({std::min(a, b), std::max(a, b)});
    if (it == by_edge.end() || it->second.size() != 2) return false;
    out = it->second[0] == s ? it->second[1] : it->second[0];
    return true;
  };
  // Whether side t continues the run whose last side is s with partner ps: t's partner follows ps on
  // the same loop, the vertex they share being the same surface vertex.
  auto continues = [&](const Side& ps, const Side& pt) {
    if (ps.piece != pt.piece || ps.loop != pt.loop) return false;
    const int n = size_of(ps);
    return pt.i == (ps.i + n - 1) % n || pt.i == (ps.i + 1) % n;
  };

  std::set<Side> used;
  std::vector<PatternSeam> seams;
  for (size_t p = 0; p < outlines.size(); ++p)
    for (size_t l = 0; l < outlines[p].size(); ++l) {
      const int n = static_cast<int>(outlines[p][l].source.size());
      auto side = [&](int i) { return Side{static_cast<int>(p), static_cast<int>(l), ((i % n) + n) % n}; };
      // start where a run begins (the side before has another partner), so that no run wraps around
      int start = 0;
      for (int i = 0; i < n; ++i) {
        Side a, b;
        const bool ha = partner(side(i - 1), a), hb = partner(side(i), b);
        if (hb && (!ha || !continues(a, b))) {
          start = i;
          break;
        }
      }
      for (int k = 0; k < n;) {
        const Side s0 = side(start + k);
        Side ps0;
        if (used.count(s0) || !partner(s0, ps0) || used.count(ps0)) {
          ++k;
          continue;
        }
        std::vector<Side> run = {s0}, mates = {ps0};
        used.insert(s0);
        used.insert(ps0);
        int m = k + 1;
        while (m < n) {
          const Side s = side(start + m);
          Side ps;
          if (used.count(s) || !partner(s, ps) || used.count(ps) || !continues(mates.back(), ps)) break;
          run.push_back(s);
          mates.push_back(ps);
          used.insert(s);
          used.insert(ps);
          ++m;
        }
        k = m;
        PatternSeam seam;
        seam.side[0] = {static_cast<int>(p), static_cast<int>(l), {}, 0};
        seam.side[1] = {mates[0].piece, mates[0].loop, {}, 0};
        const OutlineLoop& A = outlines[p][l];
        const OutlineLoop& B = outlines[static_cast<size_t>(mates[0].piece)][static_cast<size_t>(mates[0].loop)];
        const int nb = static_cast<int>(B.source.size());
        // point of B's side `ms` at the surface vertex v (one of its two ends)
        auto b_point = [&](const Side& ms, int v) { return B.source[static_cast<size_t>(ms.i)] == v ? ms.i : (ms.i + 1) % nb; };
        for (size_t r = 0; r < run.size(); ++r) {
          const int ia = run[r].i;
          if (r == 0) {
            seam.side[0].points.push_back(ia);
            seam.side[1].points.push_back(b_point(mates[r], A.source[static_cast<size_t>(ia)]));
          }
          const int ja = (ia + 1) % n;
          seam.side[0].points.push_back(ja);
          seam.side[1].points.push_back(b_point(mates[r], A.source[static_cast<size_t>(ja)]));
        }
        seam.closed = static_cast<int>(run.size()) == n;
        for (int s = 0; s < 2; ++s)
          seam.side[s].flat_length = polyline_length(s == 0 ? A : B, seam.side[s].points);
        for (size_t q = 1; q < seam.side[0].points.size(); ++q)
          seam.length_3d += (A.X.row(seam.side[0].points[q]) - A.X.row(seam.side[0].points[q - 1])).norm();
        seams.push_back(std::move(seam));
      }
    }
  return seams;
}

}  // namespace unfurl
