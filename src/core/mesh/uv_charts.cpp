#include "core/mesh/uv_charts.h"

#include <cstdint>
#include <unordered_map>

#include "core/error.h"
#include "core/mesh/disjoint_sets.h"

namespace unfurl {

UvCharts uv_charts(const TriMesh& m) {
  if (!m.has_uv()) throw InvalidInput(error_message("uv_charts", "mesh has no per-corner texture coordinates"));
  const int nf = m.num_faces();
  const auto nuv = static_cast<int>(m.UV.rows());
  if (nf > 0 && (m.FUV.minCoeff() < 0 || m.FUV.maxCoeff() >= nuv))
    throw InvalidInput(error_message("uv_charts", "texture coordinate index out of range"));
  DisjointSets sets(nf);
  std::unordered_map<std::uint64_t, int> first_face;
  first_face.reserve(static_cast<size_t>(3 * nf));
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.FUV(f, k), b = m.FUV(f, (k + 1) % 3);
      if (a == b) continue;
      const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
      const auto [it, inserted] = first_face.emplace(lo << 32 | hi, f);
      if (!inserted) sets.unite(it->second, f);
    }
  UvCharts out;
  out.chart.resize(nf);
  std::unordered_map<int, int> label;
  for (int f = 0; f < nf; ++f) {
    const auto [it, inserted] = label.emplace(sets.find(f), out.count);
    if (inserted) ++out.count;
    out.chart[f] = it->second;
  }
  return out;
}

}  // namespace unfurl
