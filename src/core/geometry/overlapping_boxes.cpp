#include "core/geometry/overlapping_boxes.h"

#include <algorithm>

namespace unfurl {

std::vector<std::pair<int, int>> overlapping_boxes(const std::vector<Eigen::AlignedBox2d>& boxes) {
  std::vector<int> order;
  order.reserve(boxes.size());
  for (size_t k = 0; k < boxes.size(); ++k)
    if (!boxes[k].isEmpty()) order.push_back(static_cast<int>(k));
  const auto box = [&](int k) -> const Eigen::AlignedBox2d& { return boxes[static_cast<size_t>(k)]; };
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const double xa = box(a).min().x(), xb = box(b).min().x();
    return xa != xb ? xa < xb : a < b;
  });
  std::vector<std::pair<int, int>> out;
  for (size_t s = 0; s < order.size(); ++s) {
    const Eigen::AlignedBox2d& A = box(order[s]);
    for (size_t t = s + 1; t < order.size(); ++t) {
      const Eigen::AlignedBox2d& B = box(order[t]);
      if (B.min().x() > A.max().x()) break;  // this box and every later one start right of A
      if (B.min().y() > A.max().y() || A.min().y() > B.max().y()) continue;
      out.emplace_back(std::min(order[s], order[t]), std::max(order[s], order[t]));
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace unfurl
