#include "buffer_update.h"

#include <algorithm>
#include <cmath>

namespace unfurl::viewer {

std::vector<PieceUpload> plan_piece_uploads(const std::vector<const PieceMesh*>& held,
                                            const std::vector<PieceMesh>& next, double tol) {
  std::vector<PieceUpload> plan(next.size());
  std::vector<bool> used(held.size(), false);
  for (size_t k = 0; k < next.size(); ++k) {
    const PieceMesh& n = next[k];
    if (n.mesh.num_faces() == 0) continue;  // an empty piece is uploaded as nothing
    for (size_t h = 0; h < held.size(); ++h) {
      if (used[h] || !held[h] || !same_triangles(*held[h], n)) continue;
      // Pieces are disjoint, so at most one held piece has these triangles.
      used[h] = true;
      plan[k].held = static_cast<int>(h);
      Eigen::Vector2d t;
      if (translated_copy(*held[h], n, tol, t)) {
        plan[k].kind = PieceUpload::Kind::keep;
        plan[k].shift = t;
      } else {
        plan[k].kind = PieceUpload::Kind::rewrite_uv;
      }
      break;
    }
  }
  return plan;
}

double translation_tolerance(const std::vector<PieceMesh>& next) {
  double m = 1.0;
  for (const PieceMesh& p : next)
    if (p.mesh.UV.size() > 0) m = std::max(m, p.mesh.UV.cwiseAbs().maxCoeff());
  return 1e-9 * m;
}

std::string describe_uploads(const std::vector<PieceUpload>& plan, const std::vector<PieceMesh>& next) {
  int uploaded = 0, rewritten = 0, moved = 0, unchanged = 0, faces = 0;
  for (size_t k = 0; k < plan.size(); ++k) {
    switch (plan[k].kind) {
      case PieceUpload::Kind::upload:
        ++uploaded;
        faces += next[k].mesh.num_faces();
        break;
      case PieceUpload::Kind::rewrite_uv:
        ++rewritten;
        break;
      case PieceUpload::Kind::keep:
        ++(plan[k].shift.isZero(0.0) ? unchanged : moved);
        break;
    }
  }
  if (unchanged == static_cast<int>(plan.size())) return "unchanged";
  return "uploaded " + std::to_string(uploaded) + " of " + std::to_string(plan.size()) + " pieces (" +
         std::to_string(faces) + " faces), UVs rewritten " + std::to_string(rewritten) + ", moved " +
         std::to_string(moved) + ", unchanged " + std::to_string(unchanged);
}

}  // namespace unfurl::viewer
