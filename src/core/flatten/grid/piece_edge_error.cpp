#include "core/flatten/grid/piece_edge_error.h"

#include <cmath>

#include "core/flatten/grid/check_piece.h"

namespace unfurl {

PieceEdges piece_edges(const SampledGrid& g, const IndexRect& rect) {
  PieceEdges e;
  const double tol = coincidence_tolerance(g);
  const int ni = rect.ni(), nj = rect.nj();
  auto M = [&](int p) { return g.M.row(g.index(rect.i0 + p / nj, rect.j0 + p % nj)); };
  auto same = [&](int x, int y) { return (M(x) - M(y)).norm() <= tol; };
  auto tri = [&](int x, int y, int z) {
    if (same(x, y) || same(y, z) || same(x, z)) return;
    const int v[3] = {x, y, z};
    for (int k = 0; k < 3; ++k) {
      e.a.push_back(v[k]);
      e.b.push_back(v[(k + 1) % 3]);
      e.len.push_back((M(v[k]) - M(v[(k + 1) % 3])).norm());
    }
  };
  for (int a = 1; a < ni; ++a)
    for (int b = 1; b < nj; ++b) {
      const int p = (a - 1) * nj + (b - 1), q = a * nj + (b - 1), c = (a - 1) * nj + b, d = a * nj + b;
      tri(p, q, c);
      tri(c, q, d);
    }
  if (ni == 1 || nj == 1)  // no triangles: the grid edges of the single row or column
    for (int p = 0; p + 1 < ni * nj; ++p)
      if (!same(p, p + 1)) {
        e.a.push_back(p);
        e.b.push_back(p + 1);
        e.len.push_back((M(p) - M(p + 1)).norm());
      }
  double s = 0;
  for (double l : e.len) s += l;
  e.mean_len = e.len.empty() ? 0 : s / static_cast<double>(e.len.size());
  return e;
}

double piece_edge_error(const PieceEdges& e, const MatrixX2d& P) {
  if (e.len.empty()) return 0;
  double s = 0;
  for (size_t k = 0; k < e.len.size(); ++k) s += std::abs((P.row(e.a[k]) - P.row(e.b[k])).norm() - e.len[k]) / e.len[k];
  return s / static_cast<double>(e.len.size());
}

double piece_edge_error(const SampledGrid& g, const GridPiece& piece) {
  detail::check_piece(g, piece);
  return piece_edge_error(piece_edges(g, piece.rect), piece.P);
}

}  // namespace unfurl
