#include "core/flatten/grid/piece_mesh.h"

#include <algorithm>
#include <vector>

#include "core/flatten/grid/check_piece.h"

namespace unfurl {

TriMesh piece_mesh(const SampledGrid& g, const GridPiece& piece) {
  detail::check_piece(g, piece);
  const IndexRect& r = piece.rect;
  const int ni = r.ni(), nj = r.nj();
  const double tol = coincidence_tolerance(g);
  TriMesh m;
  m.V.resize(static_cast<Eigen::Index>(ni) * nj, 3);
  for (int a = 0; a < ni; ++a)
    for (int b = 0; b < nj; ++b) m.V.row(a * nj + b) = g.M.row(g.index(r.i0 + a, r.j0 + b));
  auto same = [&](int x, int y) { return (m.V.row(x) - m.V.row(y)).norm() <= tol; };
  std::vector<Eigen::Vector3i> tris;
  tris.reserve(static_cast<size_t>(2 * std::max(0, ni - 1) * std::max(0, nj - 1)));
  for (int a = 1; a < ni; ++a)
    for (int b = 1; b < nj; ++b) {
      const int p = (a - 1) * nj + (b - 1), q = a * nj + (b - 1), c = (a - 1) * nj + b, d = a * nj + b;
      if (!same(p, q) && !same(q, c) && !same(p, c)) tris.emplace_back(p, q, c);
      if (!same(c, q) && !same(q, d) && !same(c, d)) tris.emplace_back(c, q, d);
    }
  m.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (size_t t = 0; t < tris.size(); ++t) m.F.row(static_cast<Eigen::Index>(t)) = tris[t].transpose();
  m.UV = piece.P;
  m.FUV = m.F;
  return m;
}

}  // namespace unfurl
