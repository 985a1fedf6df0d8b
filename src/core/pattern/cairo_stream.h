#pragma once
/// A cairo write callback that appends to a std::string (for the SVG and PDF stream surfaces).
#include <cairo.h>

#include <string>

namespace unfurl {

/// cairo_write_func_t appending `length` bytes to the std::string at `closure`.
inline cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace unfurl
