#include "planar_projection.h"

#include <algorithm>
#include <array>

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

}  // namespace unfurl::viewer
