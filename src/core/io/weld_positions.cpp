#include "core/io/weld_positions.h"

#include <algorithm>

#include "core/io/first_occurrence_ids.h"

namespace unfurl {

TriMesh weld_positions(const std::vector<double>& P, const std::vector<int>& corners) {
  const int n = static_cast<int>(P.size() / 3);
  int nv = 0;
  const std::vector<int> id = detail::first_occurrence_ids(
      n,
      [&](int a, int b) {
        const double* pa = &P[3 * static_cast<std::size_t>(a)];
        const double* pb = &P[3 * static_cast<std::size_t>(b)];
        return std::lexicographical_compare(pa, pa + 3, pb, pb + 3);
      },
      nv);
  TriMesh m;
  m.V.resize(nv, 3);
  for (int g = n - 1; g >= 0; --g) {
    for (int c = 0; c < 3; ++c) {
      m.V(id[g], c) = P[3 * static_cast<std::size_t>(g) + c];
    }
  }
  m.F.resize(static_cast<Eigen::Index>(corners.size() / 3), 3);
  for (std::size_t i = 0; i < corners.size(); ++i) {
    m.F(static_cast<Eigen::Index>(i / 3), static_cast<Eigen::Index>(i % 3)) = id[corners[i]];
  }
  return m;
}

}  // namespace unfurl
