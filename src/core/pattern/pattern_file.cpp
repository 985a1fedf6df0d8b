#include "core/pattern/pattern_file.h"

#include "core/error.h"
#include "core/io/mesh_file.h"
#include "core/pattern/pattern_dxf.h"
#include "core/pattern/pattern_svg.h"

namespace unfurl {

bool is_pattern_file_name(const std::string& path) {
  const std::string ext = mesh_file_extension(path);
  return ext == ".svg" || ext == ".pdf" || ext == ".dxf";
}

std::string pattern_file_bytes(const Pattern& p, const std::string& path, const PageOptions& page) {
  const std::string ext = mesh_file_extension(path);
  if (ext == ".svg") return pattern_svg(p);
  if (ext == ".pdf") return pattern_pdf(p, page);
  if (ext == ".dxf") return pattern_dxf(p);
  throw InvalidInput(error_message(path, "a pattern is written as .svg, .pdf or .dxf"));
}

}  // namespace unfurl
