#include "core/pattern/pattern_svg.h"

#include <cairo-svg.h>
#include <cairo.h>

#include "core/pattern/cairo_stream.h"

namespace unfurl {

std::string pattern_svg(const Pattern& p, const DrawOptions& opts) {
  std::string bytes;
  const Eigen::Vector2d size = p.bounds.sizes();
  // With the document unit mm, cairo 1.16 writes width="<w>mm" and viewBox="0 0 <w> <h>" from the
  // surface size as given: creating it with the size in mm makes one user unit one millimetre.
  cairo_surface_t* s = cairo_svg_surface_create_for_stream(append_to_string, &bytes, size.x(), size.y());
  cairo_svg_surface_set_document_unit(s, CAIRO_SVG_UNIT_MM);
  cairo_t* cr = cairo_create(s);
  draw_pattern(cr, p, opts);
  finish_cairo_document(cr, s, "SVG pattern");
  return bytes;
}

}  // namespace unfurl
