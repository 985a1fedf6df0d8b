#include "core/pattern/pattern_pdf.h"

#include <cairo-pdf.h>
#include <cairo.h>

#include <cmath>
#include <string>

#include "core/error.h"
#include "core/pattern/cairo_stream.h"

namespace unfurl {

namespace {
constexpr double kPtPerMm = 72.0 / 25.4;
}

Eigen::Vector2d paper_mm(PaperSize s) { return s == PaperSize::a4 ? Eigen::Vector2d(210, 297) : Eigen::Vector2d(215.9, 279.4); }

PageTiling page_tiling(const Eigen::Vector2d& size_mm, const PageOptions& opts) {
  PageTiling t;
  if (!opts.paper) return t;
  const Eigen::Vector2d content = paper_mm(*opts.paper).array() - 2 * opts.margin_mm;
  if (!(opts.margin_mm >= 0) || !(opts.overlap_mm >= 0) || content.minCoeff() <= opts.overlap_mm)
    throw InvalidInput(error_message("page", "margins and overlap leave no room to print"));
  t.step_x = content.x() - opts.overlap_mm;
  t.step_y = content.y() - opts.overlap_mm;
  t.columns = std::max(1, static_cast<int>(std::ceil((size_mm.x() - opts.overlap_mm) / t.step_x - 1e-9)));
  t.rows = std::max(1, static_cast<int>(std::ceil((size_mm.y() - opts.overlap_mm) / t.step_y - 1e-9)));
  return t;
}

std::string pattern_pdf(const Pattern& p, const PageOptions& page, const DrawOptions& opts) {
  std::string bytes;
  const Eigen::Vector2d size = p.bounds.sizes();
  const PageTiling t = page_tiling(size, page);
  const Eigen::Vector2d paper = page.paper ? paper_mm(*page.paper) : size;
  cairo_surface_t* s = cairo_pdf_surface_create_for_stream(append_to_string, &bytes, paper.x() * kPtPerMm, paper.y() * kPtPerMm);
  cairo_t* cr = cairo_create(s);
  cairo_scale(cr, kPtPerMm, kPtPerMm);  // user space: mm
  for (int r = 0; r < t.rows; ++r)
    for (int c = 0; c < t.columns; ++c) {
      cairo_save(cr);
      if (page.paper) {
        const Eigen::Vector2d content = paper.array() - 2 * page.margin_mm;
        cairo_rectangle(cr, page.margin_mm, page.margin_mm, content.x(), content.y());
        cairo_clip(cr);
        cairo_translate(cr, page.margin_mm - c * t.step_x, page.margin_mm - r * t.step_y);
      }
      draw_pattern(cr, p, opts);
      if (page.paper) {  // a cross and circle in the middle of every overlap, on both pages
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_set_line_width(cr, 0.2);
        for (int i = 0; i <= t.columns; ++i)
          for (int j = 0; j <= t.rows; ++j) {
            const double x = i * t.step_x + page.overlap_mm / 2, y = j * t.step_y + page.overlap_mm / 2;
            cairo_move_to(cr, x - 4, y);
            cairo_line_to(cr, x + 4, y);
            cairo_move_to(cr, x, y - 4);
            cairo_line_to(cr, x, y + 4);
            cairo_new_sub_path(cr);
            cairo_arc(cr, x, y, 2.5, 0, 2 * M_PI);
            cairo_stroke(cr);
          }
      }
      cairo_restore(cr);
      if (page.paper) {
        cairo_save(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
        cairo_set_font_size(cr, 3.5);
        const std::string label = "row " + std::to_string(r + 1) + " of " + std::to_string(t.rows) + ", column " +
                                  std::to_string(c + 1) + " of " + std::to_string(t.columns) +
                                  "  (overlap " + std::to_string(static_cast<int>(page.overlap_mm)) + " mm: align the crosses)";
        cairo_move_to(cr, page.margin_mm, page.margin_mm - 3);
        cairo_show_text(cr, label.c_str());
        cairo_restore(cr);
      }
      cairo_show_page(cr);
    }
  finish_cairo_document(cr, s, "PDF pattern");
  return bytes;
}

}  // namespace unfurl
