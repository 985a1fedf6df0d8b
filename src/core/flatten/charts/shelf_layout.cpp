#include "core/flatten/charts/shelf_layout.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace unfurl {

std::vector<Eigen::Vector2d> shelf_layout(const std::vector<Eigen::AlignedBox2d>& boxes) {
  struct Box {
    Eigen::Vector2d lo, size;
  };
  std::vector<Box> b;
  double total = 0, widest = 0;
  for (const Eigen::AlignedBox2d& box : boxes) {
    if (box.isEmpty()) {
      b.push_back({Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()});
      continue;
    }
    const Eigen::Vector2d lo = box.min(), hi = box.max();
    b.push_back({lo, hi - lo});
    total += (hi - lo).prod();
    widest = std::max(widest, (hi - lo).x());
  }
  double max_dim = 0;
  for (const Box& x : b) max_dim = std::max(max_dim, x.size.maxCoeff());
  const double margin = std::max(1.0, 0.03 * max_dim);
  const double row_width = std::max(widest, 1.5 * std::sqrt(std::max(total, 0.0)));
  std::vector<size_t> order(b.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t p, size_t q) { return b[p].size.y() > b[q].size.y(); });
  std::vector<Eigen::Vector2d> offsets(b.size(), Eigen::Vector2d::Zero());
  double x = 0, y = 0, row_h = 0;
  for (size_t k : order) {
    if (boxes[k].isEmpty()) continue;
    if (x > 0 && x + b[k].size.x() > row_width) {
      x = 0;
      y += row_h + margin;
      row_h = 0;
    }
    offsets[k] = Eigen::Vector2d(x, y) - b[k].lo;
    x += b[k].size.x() + margin;
    row_h = std::max(row_h, b[k].size.y());
  }
  return offsets;
}

void layout_vertex_pieces(const std::vector<int>& vertex_piece, int num_pieces, MatrixX2d& uv) {
  std::vector<Eigen::AlignedBox2d> boxes(static_cast<size_t>(num_pieces));
  for (Eigen::Index v = 0; v < uv.rows(); ++v) {
    const int c = vertex_piece[static_cast<size_t>(v)];
    if (c >= 0) boxes[static_cast<size_t>(c)].extend(Eigen::Vector2d(uv.row(v).transpose()));
  }
  const std::vector<Eigen::Vector2d> offsets = shelf_layout(boxes);
  for (Eigen::Index v = 0; v < uv.rows(); ++v) {
    const int c = vertex_piece[static_cast<size_t>(v)];
    if (c >= 0) uv.row(v) += offsets[static_cast<size_t>(c)].transpose();
  }
}

}  // namespace unfurl
