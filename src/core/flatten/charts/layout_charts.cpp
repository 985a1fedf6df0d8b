#include "core/flatten/charts/layout_charts.h"

#include "core/flatten/charts/shelf_layout.h"

namespace unfurl {

void layout_charts(std::vector<Chart>& charts) {
  std::vector<Eigen::AlignedBox2d> boxes;
  boxes.reserve(charts.size());
  for (const Chart& c : charts) boxes.push_back(own_bounds(c));
  const std::vector<Eigen::Vector2d> t = shelf_layout(boxes);
  for (size_t k = 0; k < charts.size(); ++k) charts[k].placement = {t[k], 0.0};
}

}  // namespace unfurl
