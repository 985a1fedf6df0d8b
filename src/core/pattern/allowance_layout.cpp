#include "core/pattern/allowance_layout.h"

#include "core/flatten/charts/shelf_layout.h"

namespace unfurl {

std::vector<ChartPlacement> allowance_layout(const Flattening& f, double allowance_mm, double miter_limit) {
  std::vector<Eigen::AlignedBox2d> boxes;
  const double reach = allowance_mm * miter_limit;
  for (const Chart& c : f.charts) {
    Eigen::AlignedBox2d b = own_bounds(c);
    if (!b.isEmpty()) b = Eigen::AlignedBox2d(b.min().array() - reach, b.max().array() + reach);
    boxes.push_back(b);
  }
  const std::vector<Eigen::Vector2d> t = shelf_layout(boxes);
  std::vector<ChartPlacement> out;
  for (const Eigen::Vector2d& v : t) out.push_back({v, 0.0});
  return out;
}

}  // namespace unfurl
