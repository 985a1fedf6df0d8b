#pragma once
/// The pattern in the viewer: the pattern of the shown result made as the command line makes it, the
/// pieces shown in its layout in the pattern view with its grain lines, notches and (with an
/// allowance) cut lines drawn over them, and its files written by the command line's writers.
#include <string>

#include "app_state.h"

namespace unfurl::viewer {

/// Remakes state.pattern when the result or state.pattern_settings changed since it was made (and
/// only then): pattern_layout and make_pattern of state.result->flat. A result that makes no pattern
/// (not in mm, a piece wider than the sheet, ...) leaves no pattern and its reason in
/// state.pattern.error. Returns true when it remade it. No GL.
bool update_pattern(AppState& state);

/// update_pattern, then the marks' GPU lines when the pattern was remade, listed in
/// state.scene.pattern_overlays in the colours and widths of scene.lines (cut lines, grain lines, notches); the pattern camera is framed again when the layout changed. Needs a
/// current context.
void prepare_pattern_lines(AppState& state);

/// Writes state.pattern's pattern to `path` (.svg, .pdf with the settings' page, .dxf) as `unfurl
/// flatten --pattern` writes it (pattern_file_bytes), atomically as export_flattening. Throws
/// InvalidInput when there is no pattern (with its reason) or for another extension, IoError for a
/// failed write.
void export_pattern(const AppState& state, const std::string& path);

/// One line per seam of the shown pattern: seam_text, then "  OVER" when it misses seam_tolerance.h's
/// goal. Empty without a pattern.
std::vector<std::string> seam_lines(const AppState& state);

}  // namespace unfurl::viewer
