#include "core/io/gltf_corners.h"

#include "core/io/first_occurrence_ids.h"

namespace unfurl::detail {

GltfCorners gltf_corners(const MatrixX3i& F, const MatrixX3i& FUV, int num_uv) {
  const int nc = 3 * static_cast<int>(F.rows());
  auto key = [&](int c) { return static_cast<long long>(F(c / 3, c % 3)) * num_uv + FUV(c / 3, c % 3); };
  int ng = 0;
  const std::vector<int> gid = first_occurrence_ids(
      nc, [&](int a, int b) { return key(a) < key(b); }, ng);
  GltfCorners g;
  g.vertex.resize(static_cast<std::size_t>(ng));
  g.uv.resize(static_cast<std::size_t>(ng));
  g.indices.resize(static_cast<std::size_t>(nc));
  for (int c = 0; c < nc; ++c) {
    const std::size_t id = static_cast<std::size_t>(gid[static_cast<std::size_t>(c)]);
    g.vertex[id] = F(c / 3, c % 3);
    g.uv[id] = FUV(c / 3, c % 3);
    g.indices[static_cast<std::size_t>(c)] = static_cast<std::uint32_t>(id);
  }
  return g;
}

}  // namespace unfurl::detail
