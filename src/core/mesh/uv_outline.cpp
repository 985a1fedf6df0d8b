#include "core/mesh/uv_outline.h"

#include <algorithm>
#include <string>
#include <vector>

#include "core/error.h"

namespace unfurl {

MatrixX2i uv_outline(const TriMesh& mesh) {
  if (!mesh.has_uv()) return MatrixX2i(0, 2);
  const int nf = mesh.num_faces();
  const int nuv = static_cast<int>(mesh.UV.rows());
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.FUV(f, k);
      if (a < 0 || a >= nuv)
        throw InvalidInput(error_message("uv_outline", "FUV(" + std::to_string(f) + ", " + std::to_string(k) +
                                                           ") = " + std::to_string(a) + " outside 0.." +
                                                           std::to_string(nuv - 1)));
    }
  // Sides bucketed by their smaller UV index (a counting sort), each bucket sorted by the larger:
  // lexicographic order in O(#F) for bounded valence, where one sort of all sides cost O(#F log #F)
  // (5% of automatic pieces at 100k faces, which check every piece they try).
  std::vector<int> start(static_cast<size_t>(nuv) + 1, 0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.FUV(f, k), b = mesh.FUV(f, (k + 1) % 3);
      if (a != b) ++start[static_cast<size_t>(std::min(a, b)) + 1];
    }
  for (size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
  std::vector<int> larger(static_cast<size_t>(start.back()));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.FUV(f, k), b = mesh.FUV(f, (k + 1) % 3);
      if (a != b) larger[static_cast<size_t>(fill[static_cast<size_t>(std::min(a, b))]++)] = std::max(a, b);
    }
  std::vector<int> outline;  // pairs, flattened
  for (int a = 0; a < nuv; ++a) {
    const auto lo = larger.begin() + start[static_cast<size_t>(a)],
               hi = larger.begin() + start[static_cast<size_t>(a) + 1];
    std::sort(lo, hi);
    for (auto i = lo; i != hi;) {
      auto j = i + 1;
      while (j != hi && *j == *i) ++j;
      if (j - i == 1) {
        outline.push_back(a);
        outline.push_back(*i);
      }
      i = j;
    }
  }
  const Eigen::Index n = static_cast<Eigen::Index>(outline.size() / 2);
  MatrixX2i out(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) {
    out(i, 0) = outline[static_cast<size_t>(2 * i)];
    out(i, 1) = outline[static_cast<size_t>(2 * i + 1)];
  }
  return out;
}

}  // namespace unfurl
