#include "core/flatten/charts/seam_length.h"

#include <algorithm>

#include "core/mesh/topology.h"

namespace unfurl {

SeamLength seam_length(const Flattening& f) {
  SeamLength s;
  s.per_piece_mm.assign(static_cast<size_t>(std::max(f.num_pieces, 0)), 0.0);
  const TriMesh m = assembled_mesh(f);
  if (m.num_faces() == 0) return s;
  const EdgeTopology topo = edge_topology(m);
  const bool uv = m.has_uv();
  const bool pieces = f.piece.size() == m.num_faces();
  std::vector<int> touched;
  for (int e = 0; e < topo.num_edges(); ++e) {
    if (topo.valence(e) < 2) continue;
    const int a = topo.E(e, 0), b = topo.E(e, 1);
    bool cut = false;
    int ua = -1, ub = -1, p0 = -1;
    touched.clear();
    for (int i = topo.edge_start[static_cast<size_t>(e)]; i < topo.edge_start[static_cast<size_t>(e) + 1]; ++i) {
      const int h = topo.edge_halfedges[static_cast<size_t>(i)], t = h / 3, k = h % 3;
      const int p = pieces ? f.piece[t] : 0;
      if (p0 < 0) p0 = p;
      cut = cut || p != p0;
      if (std::find(touched.begin(), touched.end(), p) == touched.end()) touched.push_back(p);
      if (uv) {
        const bool forward = m.F(t, k) == a;
        const int x = m.FUV(t, forward ? k : (k + 1) % 3), y = m.FUV(t, forward ? (k + 1) % 3 : k);
        if (ua < 0) {
          ua = x;
          ub = y;
        }
        cut = cut || x != ua || y != ub;
      }
    }
    if (!cut) continue;
    const double len = (m.V.row(a) - m.V.row(b)).norm();
    s.total_mm += len;
    for (int p : touched)
      if (p >= 0 && p < static_cast<int>(s.per_piece_mm.size())) s.per_piece_mm[static_cast<size_t>(p)] += len;
  }
  return s;
}

}  // namespace unfurl
