#include "core/pattern/overlapping_regions.h"

#include "core/geometry/overlapping_boxes.h"
#include "core/pattern/clipper_paths.h"

namespace unfurl {

std::vector<std::pair<int, int>> overlapping_regions(const std::vector<std::vector<MatrixX2d>>& regions,
                                                     double min_area_mm2) {
  // Clipper rounds each coordinate to 1 / kClipperScale mm: a box widened by that much holds the
  // rounded polygons, so a pair whose widened boxes do not meet has no intersection at all.
  const double pad = 1 / kClipperScale;
  std::vector<Eigen::AlignedBox2d> box(regions.size());
  for (size_t k = 0; k < regions.size(); ++k) {
    for (const MatrixX2d& P : regions[k])
      for (Eigen::Index i = 0; i < P.rows(); ++i) box[k].extend(Eigen::Vector2d(P(i, 0), P(i, 1)));
    if (!box[k].isEmpty()) box[k] = Eigen::AlignedBox2d(box[k].min().array() - pad, box[k].max().array() + pad);
  }
  std::vector<std::pair<int, int>> out;
  for (const auto& [a, b] : overlapping_boxes(box))
    if (intersection_area(regions[static_cast<size_t>(a)], regions[static_cast<size_t>(b)]) > min_area_mm2)
      out.emplace_back(a, b);
  return out;
}

}  // namespace unfurl
