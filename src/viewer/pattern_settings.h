#pragma once
/// What the viewer's Pattern panel sets (the pattern and nesting flags of `unfurl flatten`) and the
/// pattern it made from them for the shown result, with its lines on the GPU.
#include <optional>
#include <string>

#include "core/pattern/pattern.h"
#include "core/pattern/pattern_layout.h"
#include "core/pattern/pattern_pdf.h"
#include "render/line_buffers.h"

namespace unfurl::viewer {

/// The pattern options, as the command line's --seam-allowance, --grain, --notch-spacing,
/// --sheet-width, --spacing, --mirror-pieces and --page set them.
struct PatternSettings {
  double allowance_mm = 0;
  std::optional<double> grain_deg;
  double notch_spacing_mm = PatternOptions{}.notch_spacing_mm;
  std::optional<double> sheet_width_mm;  ///< nest on a sheet this wide (none: no nesting)
  double spacing_mm = NestOptions{}.spacing_mm;
  bool mirror_pieces = false;  ///< the nesting may mirror pieces (--mirror-pieces)
  std::optional<PaperSize> page;  ///< PDF export tiled on this paper (none: one page)
  bool operator==(const PatternSettings&) const = default;

  PatternOptions pattern_options() const;
  PatternLayoutOptions layout_options() const;
  PageOptions page_options() const;
};

/// The pattern of the shown result (pattern_layout, then make_pattern, as `unfurl flatten --pattern`
/// makes it), remade when the result or the settings change, and its marks as GPU lines.
struct PatternView {
  long long result = -1;        ///< AppState::result_serial it was made for (-1: none)
  PatternSettings made_with;    ///< the settings it was made with
  std::optional<PatternLayout> layout;  ///< the charts placed for the pattern (and the nesting)
  std::optional<Pattern> pattern;
  std::string error;            ///< why there is no pattern (shown in the panel), or ""
  std::optional<render::LineBuffers> grain, notches, cut;
  std::string path, suggestion;  ///< the panel's file name field and the name suggested for it
  std::string confirm;           ///< a path that exists, waiting for "overwrite" or "keep it"
  std::string export_error;      ///< why the last export failed (shown in the panel), or ""
  std::string export_status;     ///< "wrote PATH" after an export
};

}  // namespace unfurl::viewer
