#include "mesh_pair.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <utility>

#include "core/io/mesh_file.h"

namespace unfurl::viewer {

void set_planar_projection_uv(TriMesh& mesh) {
  const Eigen::Vector3d lo = mesh.V.colwise().minCoeff(), hi = mesh.V.colwise().maxCoeff();
  const Eigen::Vector3d size = hi - lo;
  std::array<int, 3> axes{0, 1, 2};
  std::sort(axes.begin(), axes.end(), [&](int a, int b) { return size[a] > size[b]; });
  const int u = std::min(axes[0], axes[1]), v = std::max(axes[0], axes[1]);
  mesh.UV.resize(mesh.V.rows(), 2);
  mesh.UV.col(0) = mesh.V.col(u).array() - lo[u];
  mesh.UV.col(1) = mesh.V.col(v).array() - lo[v];
  mesh.FUV = mesh.F;
}

MeshPair mesh_pair_from_obj(const std::string& path) {
  MeshPair pair;
  pair.flat = read_mesh(path);
  pair.source = path;
  pair.catmull = pair.flat;
  set_planar_projection_uv(pair.catmull);
  pair.catmull_label = "projection";
  if (pair.flat.has_uv()) {
    pair.flat_label = "file UVs";
    // A 3D edge is a seam where its two faces use different UV indices on it.
    std::map<std::pair<int, int>, std::pair<int, int>> first_uv;  // edge -> UV pair of the first face
    const TriMesh& m = pair.flat;
    for (int f = 0; f < m.num_faces(); ++f) {
      for (int k = 0; k < 3; ++k) {
        const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
        const int ta = m.FUV(f, k), tb = m.FUV(f, (k + 1) % 3);
        const auto key = std::minmax(a, b);
        const auto uv = a < b ? std::make_pair(ta, tb) : std::make_pair(tb, ta);
        const auto [it, inserted] = first_uv.try_emplace({key.first, key.second}, uv);
        if (!inserted && it->second != uv) {
          pair.seams.push_back({Eigen::Vector3d(m.V.row(a).transpose()), Eigen::Vector3d(m.V.row(b).transpose())});
        }
      }
    }
  } else {
    pair.flat = pair.catmull;
    pair.flat_label = "projection";
  }
  return pair;
}

}  // namespace unfurl::viewer
