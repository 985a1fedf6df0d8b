#pragma once
/// A cairo write callback that appends to a std::string (for the SVG and PDF stream surfaces), and
/// the end of such a drawing: everything destroyed and flushed, a failure thrown.
#include <cairo.h>

#include <string>

#include "core/error.h"

namespace unfurl {

/// cairo_write_func_t appending `length` bytes to the std::string at `closure`.
inline cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

/// Destroys `cr`, finishes and destroys `s` (which writes the rest of the document through the
/// stream), then throws IoError "WHAT: <cairo's reason>" if drawing or writing failed.
inline void finish_cairo_document(cairo_t* cr, cairo_surface_t* s, const std::string& what) {
  const cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(s);
  const cairo_status_t ss = cairo_surface_status(s);
  cairo_surface_destroy(s);
  if (st != CAIRO_STATUS_SUCCESS || ss != CAIRO_STATUS_SUCCESS)
    throw IoError(error_message(what, cairo_status_to_string(st != CAIRO_STATUS_SUCCESS ? st : ss)));
}

}  // namespace unfurl
