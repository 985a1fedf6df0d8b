#include "core/flatten/mesh/fast_marching.h"

#include <cmath>
#include <functional>
#include <queue>
#include <string>
#include <utility>

#include "core/error.h"

namespace unfurl {

namespace {

// The planar front's value at v from the fixed corners a and b of one face (see the header), or
// +infinity when its ray back from v misses the side ab.
double front_value(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& v, double Ta, double Tb) {
  const Eigen::Vector3d ab = b - a, av = v - a;
  const double c = ab.norm();
  if (!(c > 0)) return INFINITY;
  const Eigen::Vector3d ex = ab / c;
  const double vx = av.dot(ex), vy = (av - vx * ex).norm();
  if (!(vy > 0)) return INFINITY;
  const double nx = (Tb - Ta) / c;
  if (!(std::abs(nx) <= 1)) return INFINITY;
  const double ny = std::sqrt(1 - nx * nx);
  if (!(ny > 0)) return INFINITY;
  const double foot = vx - nx * vy / ny;  // where the ray back from v meets the line ab
  const double slack = 1e-12 * c;
  if (foot < -slack || foot > c + slack) return INFINITY;
  return Ta + nx * vx + ny * vy;
}

}  // namespace

Eigen::VectorXd fast_marching_distance(const MeshGraph& g, const std::vector<int>& sources,
                                       const std::vector<unsigned char>& face_mask) {
  const TriMesh& m = *g.mesh;
  const int nv = m.num_vertices();
  if (!face_mask.empty() && face_mask.size() != static_cast<size_t>(m.num_faces()))
    throw InvalidInput(error_message("fast_marching", "the face mask needs one entry per face"));
  auto usable = [&](int f) { return f >= 0 && (face_mask.empty() || face_mask[static_cast<size_t>(f)]); };
  Eigen::VectorXd T = Eigen::VectorXd::Constant(nv, INFINITY);
  std::vector<unsigned char> fixed(static_cast<size_t>(nv), 0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  for (int s : sources) {
    if (s < 0 || s >= nv)
      throw InvalidInput(error_message("fast_marching", "source vertex " + std::to_string(s) + " is outside the mesh"));
    T[s] = 0;
    q.push({0.0, s});
  }
  auto offer = [&](int v, double t) {
    if (t < T[v]) T[v] = t, q.push({t, v});
  };
  while (!q.empty()) {
    const auto [t, u] = q.top();
    q.pop();
    if (fixed[static_cast<size_t>(u)] || t > T[u]) continue;
    fixed[static_cast<size_t>(u)] = 1;
    for (int e = g.start[static_cast<size_t>(u)]; e < g.start[static_cast<size_t>(u) + 1]; ++e) {
      const int w = g.nbr[static_cast<size_t>(e)], tw = g.twin[static_cast<size_t>(e)];
      const int f1 = g.face_of[static_cast<size_t>(e)], f2 = tw >= 0 ? g.face_of[static_cast<size_t>(tw)] : -1;
      if (!usable(f1) && !usable(f2)) continue;
      if (!fixed[static_cast<size_t>(w)]) offer(w, T[u] + g.len[static_cast<size_t>(e)]);
      // The face holding u -> w: its third corner from u and w when w is fixed too.
      for (const int f : {f1, f2}) {
        if (!usable(f)) continue;
        int x = -1;
        for (int k = 0; k < 3; ++k)
          if (m.F(f, k) != u && m.F(f, k) != w) x = m.F(f, k);
        if (x < 0) continue;
        if (fixed[static_cast<size_t>(w)] && !fixed[static_cast<size_t>(x)])
          offer(x, front_value(m.V.row(u).transpose(), m.V.row(w).transpose(), m.V.row(x).transpose(), T[u], T[w]));
      }
    }
  }
  return T;
}

}  // namespace unfurl
