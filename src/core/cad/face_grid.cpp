#include "core/cad/face_grid.h"

#include <algorithm>
#include <vector>

#include "core/error.h"

namespace unfurl {

FaceGrid sample_face(const CadFace& face, int nu, int nv) {
  FaceGrid fg;
  fg.grid = sample_grid(*face.surface, nu, nv);
  const SampledGrid& g = fg.grid;
  std::vector<unsigned char> in(static_cast<size_t>(nu) * nv);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) in[static_cast<size_t>(g.index(i, j))] = face.inside(g.u[i], g.v[j]) ? 1 : 0;
  fg.free = QuadMask::all_free(nu, nv);
  for (int i = 1; i < nu; ++i)
    for (int j = 1; j < nv; ++j) {
      const int corners = in[static_cast<size_t>(g.index(i - 1, j - 1))] + in[static_cast<size_t>(g.index(i, j - 1))] +
                          in[static_cast<size_t>(g.index(i - 1, j))] + in[static_cast<size_t>(g.index(i, j))];
      if (corners == 0) {
        fg.free.take(i, j);
        ++fg.outside_quads;
      } else if (corners < 4) {
        ++fg.crossed_quads;
      }
    }
  if (fg.free.free_count() == 0)
    throw InvalidInput(error_message(face.surface->name(), "no quad of the " + std::to_string(nu) + "x" +
                                                               std::to_string(nv) +
                                                               " grid lies inside the trim (give a finer --grid)"));
  return fg;
}

MatrixX3i free_quad_triangles(const FaceGrid& fg) {
  const SampledGrid& g = fg.grid;
  const MatrixX3i all = triangulate_grid(g);
  MatrixX3i F(all.rows(), 3);
  Eigen::Index n = 0;
  for (Eigen::Index t = 0; t < all.rows(); ++t) {
    int i = 0, j = 0;  // the quad (i, j) of the triangle: its corners' largest grid indices
    for (int k = 0; k < 3; ++k) {
      i = std::max(i, all(t, k) / g.nv);
      j = std::max(j, all(t, k) % g.nv);
    }
    if (fg.free.is_free(i, j)) F.row(n++) = all.row(t);
  }
  F.conservativeResize(n, 3);
  return F;
}

}  // namespace unfurl
