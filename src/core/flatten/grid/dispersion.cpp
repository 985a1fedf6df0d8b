#include "core/flatten/grid/dispersion.h"

#include "core/flatten/grid/centroid_stencil.h"
#include "core/flatten/grid/check_piece.h"

namespace unfurl {

double mean_dispersion(const SampledGrid& g, const GridPiece& piece) {
  detail::check_piece(g, piece);
  const CentroidStencil s = centroid_stencil(g, piece.rect);
  MatrixX2d Q(piece.P.rows(), 2);
  return centroid_sweep(s, piece.P, Q, 1.0);
}

Eigen::VectorXd point_dispersion(const SampledGrid& g, const GridPiece& piece) {
  detail::check_piece(g, piece);
  const CentroidStencil s = centroid_stencil(g, piece.rect);
  return centroid_dispersion(s, piece.P);
}

std::vector<double> curve_dispersion(const SampledGrid& g, const GridPiece& piece) {
  const Eigen::VectorXd d = point_dispersion(g, piece);
  const IndexRect& r = piece.rect;
  std::vector<double> out(static_cast<size_t>(r.ni()), 0.0);
  for (int i = r.i0; i <= r.i1; ++i) {
    double sum = 0;
    for (int j = r.j0; j <= r.j1; ++j) sum += d[piece.local(i, j)];
    out[static_cast<size_t>(i - r.i0)] = sum / r.nj();
  }
  return out;
}

}  // namespace unfurl
