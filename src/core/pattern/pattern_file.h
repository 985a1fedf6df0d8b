#pragma once
/// A pattern file's bytes by its extension: the one dispatch to the SVG, PDF and DXF writers that the
/// command line (--pattern FILE) and the viewer's export buttons share.
#include <string>

#include "core/pattern/pattern.h"
#include "core/pattern/pattern_pdf.h"

namespace unfurl {

/// The bytes of `p` as the file `path` names by its extension (case-insensitive): .svg (pattern_svg),
/// .pdf (pattern_pdf, tiled by `page`) or .dxf (pattern_dxf). Throws InvalidInput naming the path for
/// any other extension, and what the writers throw.
std::string pattern_file_bytes(const Pattern& p, const std::string& path, const PageOptions& page = {});

/// Whether `path` ends in an extension pattern_file_bytes writes (.svg, .pdf, .dxf, any case).
bool is_pattern_file_name(const std::string& path);

}  // namespace unfurl
