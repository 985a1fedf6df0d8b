#pragma once
/// The pattern as PDF at true scale: one page of the pattern's size, or tiled on A4 or Letter pages
/// with an overlap between neighbours and registration marks to tape them together.
#include <optional>
#include <string>

#include "core/pattern/draw_pattern.h"

namespace unfurl {

enum class PaperSize { a4, letter };

struct PageOptions {
  std::optional<PaperSize> paper = std::nullopt;  ///< none: one page as large as the pattern
  double margin_mm = 10;           ///< unprinted border of each tiled page
  double overlap_mm = 10;          ///< pattern shown on both of two neighbouring tiled pages
};

/// Paper width and height in mm (portrait): A4 210 x 297, Letter 215.9 x 279.4.
Eigen::Vector2d paper_mm(PaperSize s);

/// How a pattern of `size_mm` is tiled: columns and rows of pages (1 x 1 without paper).
struct PageTiling {
  int columns = 1, rows = 1;
  double step_x = 0, step_y = 0;  ///< pattern mm between neighbouring pages' origins
};
PageTiling page_tiling(const Eigen::Vector2d& size_mm, const PageOptions& opts);

/// PDF bytes of `p` (cairo's PDF surface); with paper, page (r, c) shows the pattern from
/// (c step_x, r step_y) from its top left, crosses mark the middle of every overlap on both pages,
/// and each page names its row and column. Throws IoError if cairo fails, InvalidInput for margins or
/// overlaps that leave no room on the page.
std::string pattern_pdf(const Pattern& p, const PageOptions& page = {}, const DrawOptions& opts = {});

}  // namespace unfurl
