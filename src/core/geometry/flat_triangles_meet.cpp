#include "core/geometry/flat_triangles_meet.h"

#include <algorithm>

#include "core/geometry/cross2.h"

namespace unfurl {

namespace {

// Whether the closed segments pq and rs have a point in common.
bool segments_meet(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r,
                   const Eigen::Vector2d& s) {
  const double d1 = orient2(p, q, r), d2 = orient2(p, q, s), d3 = orient2(r, s, p), d4 = orient2(r, s, q);
  if ((d1 > 0 && d2 > 0) || (d1 < 0 && d2 < 0) || (d3 > 0 && d4 > 0) || (d3 < 0 && d4 < 0)) return false;
  if (d1 == 0 && d2 == 0) {  // collinear: their boxes decide
    const Eigen::Vector2d lo1 = p.cwiseMin(q), hi1 = p.cwiseMax(q), lo2 = r.cwiseMin(s), hi2 = r.cwiseMax(s);
    return (lo1.array() <= hi2.array()).all() && (lo2.array() <= hi1.array()).all();
  }
  return true;
}

// Whether p lies in the closed counter-clockwise triangle t.
bool in_closed(const FlatTriangle& t, const Eigen::Vector2d& p) {
  return orient2(t[0], t[1], p) >= 0 && orient2(t[1], t[2], p) >= 0 && orient2(t[2], t[0], p) >= 0;
}

bool shared(const std::array<int, 3>& idx, int v) { return std::find(idx.begin(), idx.end(), v) != idx.end(); }

}  // namespace

bool flat_triangles_meet(const FlatTriangle& t, const std::array<int, 3>& ti, const FlatTriangle& u,
                         const std::array<int, 3>& ui) {
  int ns = 0;  // the corners shared by index
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (ti[static_cast<size_t>(i)] == ui[static_cast<size_t>(j)]) ++ns;
  if (ns >= 3) return true;
  if (ns == 2) {  // the shared edge: the third corners strictly on opposite sides (each triangle then
                  // lies in its closed half-plane, so the two meet along the shared edge only)
    int xt = 0, xu = 0;
    while (shared(ui, ti[static_cast<size_t>(xt)])) ++xt;
    while (shared(ti, ui[static_cast<size_t>(xu)])) ++xu;
    const int a = (xt + 1) % 3, b = (xt + 2) % 3;  // the shared corners, in t's order
    const double ot = orient2(t[static_cast<size_t>(a)], t[static_cast<size_t>(b)], t[static_cast<size_t>(xt)]);
    const double ou = orient2(t[static_cast<size_t>(a)], t[static_cast<size_t>(b)], u[static_cast<size_t>(xu)]);
    return !((ot > 0 && ou < 0) || (ot < 0 && ou > 0));
  }
  // Two edges with four distinct corners (by index) must not meet at all.
  for (size_t i = 0; i < 3; ++i) {
    const size_t i1 = (i + 1) % 3;
    for (size_t j = 0; j < 3; ++j) {
      const size_t j1 = (j + 1) % 3;
      const int a = ti[i], b = ti[i1], c = ui[j], d = ui[j1];
      if (a == c || a == d || b == c || b == d) continue;
      if (segments_meet(t[i], t[i1], u[j], u[j1])) return true;
    }
  }
  // A corner of one (not shared) inside or on the other.
  for (size_t j = 0; j < 3; ++j)
    if (!shared(ti, ui[j]) && in_closed(t, u[j])) return true;
  for (size_t i = 0; i < 3; ++i)
    if (!shared(ui, ti[i]) && in_closed(u, t[i])) return true;
  // With one shared corner v, open sectors at v that overlap make an overlap whose corners other than
  // v are corners inside the other triangle or crossings of edges with four distinct corners, both
  // found above: no sector test is needed.
  return false;
}

}  // namespace unfurl
