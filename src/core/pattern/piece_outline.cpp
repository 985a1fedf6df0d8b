#include "core/pattern/piece_outline.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "core/error.h"

namespace unfurl {

double OutlineLoop::signed_area() const {
  double a = 0;
  const Eigen::Index n = P.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index j = (i + 1) % n;
    a += P(i, 0) * P(j, 1) - P(j, 0) * P(i, 1);
  }
  return 0.5 * a;
}

double OutlineLoop::perimeter() const {
  double l = 0;
  const Eigen::Index n = P.rows();
  for (Eigen::Index i = 0; i < n; ++i) l += (P.row((i + 1) % n) - P.row(i)).norm();
  return l;
}

std::vector<OutlineLoop> piece_outline(const Chart& c) {
  const TriMesh& m = c.mesh;
  if (!m.has_uv()) return {};
  const Eigen::Index nuv = m.UV.rows();
  std::vector<int> vertex_of_uv(static_cast<size_t>(nuv), -1);
  std::map<std::pair<int, int>, int> count;  // undirected UV side -> faces using it
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int t = m.FUV(f, k), v = m.F(f, k);
      if (t < 0 || t >= nuv) throw InvalidInput(error_message("chart", "texture index out of range in face " + std::to_string(f)));
      if (v < 0 || v >= m.V.rows() || static_cast<size_t>(v) >= c.source_vertex.size())
        throw InvalidInput(error_message("chart", "vertex index out of range in face " + std::to_string(f)));
      vertex_of_uv[static_cast<size_t>(t)] = v;
      const int a = m.FUV(f, k), b = m.FUV(f, (k + 1) % 3);
      if (a != b) ++count[{std::min(a, b), std::max(a, b)}];
    }
  std::multimap<int, int> next;  // directed boundary sides, interior on the left for a CCW face
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.FUV(f, k), b = m.FUV(f, (k + 1) % 3);
      if (a != b && count[{std::min(a, b), std::max(a, b)}] == 1) next.emplace(a, b);
    }
  const MatrixX2d placed = c.placement.apply(m.UV);
  std::vector<OutlineLoop> loops;
  while (!next.empty()) {
    std::vector<int> chain = {next.begin()->first};
    int at = next.begin()->second;
    next.erase(next.begin());
    while (at != chain.front()) {
      chain.push_back(at);
      auto it = next.find(at);
      if (it == next.end()) break;  // an open chain (non-manifold layout): kept as it is
      at = it->second;
      next.erase(it);
    }
    if (chain.size() < 3) continue;
    OutlineLoop L;
    L.P.resize(static_cast<Eigen::Index>(chain.size()), 2);
    L.X.resize(static_cast<Eigen::Index>(chain.size()), 3);
    for (size_t i = 0; i < chain.size(); ++i) {
      const int v = vertex_of_uv[static_cast<size_t>(chain[i])];
      L.P.row(static_cast<Eigen::Index>(i)) = placed.row(chain[i]);
      L.X.row(static_cast<Eigen::Index>(i)) = m.V.row(v);
      L.source.push_back(c.source_vertex[static_cast<size_t>(v)]);
    }
    loops.push_back(std::move(L));
  }
  std::stable_sort(loops.begin(), loops.end(), [](const OutlineLoop& a, const OutlineLoop& b) {
    return std::abs(a.signed_area()) > std::abs(b.signed_area());
  });
  if (!loops.empty() && loops.front().signed_area() < 0)  // a chart whose faces are clockwise in UV
    for (OutlineLoop& L : loops) {
      L.P = L.P.colwise().reverse().eval();
      L.X = L.X.colwise().reverse().eval();
      std::reverse(L.source.begin(), L.source.end());
    }
  return loops;
}

double chart_flat_area(const Chart& c) {
  const TriMesh& m = c.mesh;
  if (!m.has_uv()) return 0;
  double a = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const Eigen::Vector2d p = m.UV.row(m.FUV(f, 0)), q = m.UV.row(m.FUV(f, 1)), r = m.UV.row(m.FUV(f, 2));
    const Eigen::Vector2d e1 = q - p, e2 = r - p;
    a += 0.5 * std::abs(e1.x() * e2.y() - e1.y() * e2.x());
  }
  return a;  // a rotation and a translation keep areas
}

}  // namespace unfurl
