#include "render/uv_islands.h"

#include <numeric>
#include <string>
#include <vector>

#include "core/error.h"

namespace unfurl::render {

namespace {

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

}  // namespace

Eigen::VectorXi uv_islands(const TriMesh& mesh) {
  const int nf = mesh.num_faces();
  Eigen::VectorXi piece = Eigen::VectorXi::Zero(nf);
  if (!mesh.has_uv()) return piece;
  const int nuv = static_cast<int>(mesh.UV.rows());
  std::vector<int> parent(static_cast<std::size_t>(nuv));
  std::iota(parent.begin(), parent.end(), 0);
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int t = mesh.FUV(f, k);
      if (t < 0 || t >= nuv) {
        throw InvalidInput(error_message("uv_islands", "FUV(" + std::to_string(f) + ", " + std::to_string(k) +
                                                           ") = " + std::to_string(t) + " outside 0.." +
                                                           std::to_string(nuv - 1)));
      }
    }
    const int a = find_root(parent, mesh.FUV(f, 0));
    const int b = find_root(parent, mesh.FUV(f, 1));
    const int c = find_root(parent, mesh.FUV(f, 2));
    parent[b] = a;
    parent[c] = a;
  }
  std::vector<int> id(static_cast<std::size_t>(nuv), -1);
  int next = 0;
  for (int f = 0; f < nf; ++f) {
    const int r = find_root(parent, mesh.FUV(f, 0));
    if (id[r] < 0) id[r] = next++;
    piece[f] = id[r];
  }
  return piece;
}

}  // namespace unfurl::render
