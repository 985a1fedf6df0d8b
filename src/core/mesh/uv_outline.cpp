#include "core/mesh/uv_outline.h"

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "core/error.h"

namespace unfurl {

MatrixX2i uv_outline(const TriMesh& mesh) {
  if (!mesh.has_uv()) return MatrixX2i(0, 2);
  const int nf = mesh.num_faces();
  const int nuv = static_cast<int>(mesh.UV.rows());
  std::vector<std::array<int, 2>> sides;
  sides.reserve(static_cast<std::size_t>(3) * nf);
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.FUV(f, k), b = mesh.FUV(f, (k + 1) % 3);
      if (a < 0 || a >= nuv)
        throw InvalidInput(error_message("uv_outline", "FUV(" + std::to_string(f) + ", " + std::to_string(k) +
                                                           ") = " + std::to_string(a) + " outside 0.." +
                                                           std::to_string(nuv - 1)));
      if (a != b) sides.push_back({std::min(a, b), std::max(a, b)});
    }
  }
  std::sort(sides.begin(), sides.end());
  std::vector<std::array<int, 2>> outline;
  for (std::size_t i = 0; i < sides.size();) {
    std::size_t j = i + 1;
    while (j < sides.size() && sides[j] == sides[i]) ++j;
    if (j - i == 1) outline.push_back(sides[i]);
    i = j;
  }
  MatrixX2i out(static_cast<Eigen::Index>(outline.size()), 2);
  for (std::size_t i = 0; i < outline.size(); ++i) {
    out(static_cast<Eigen::Index>(i), 0) = outline[i][0];
    out(static_cast<Eigen::Index>(i), 1) = outline[i][1];
  }
  return out;
}

}  // namespace unfurl
