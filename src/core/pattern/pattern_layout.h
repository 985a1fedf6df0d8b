#pragma once
/// The layout a pattern is drawn in, apart from the layout of the flattened mesh: nested on a sheet
/// (nest_pieces.h) when a sheet width is given, else the shelf layout with room for the seam
/// allowance (allowance_layout.h) when there is one, else the flattening's own. The command line and
/// the viewer both lay their patterns out with it, so that their files are the same.
#include <optional>

#include "core/flatten/flattening.h"
#include "core/pattern/nest_pieces.h"

namespace unfurl {

struct PatternLayoutOptions {
  double allowance_mm = 0;                          ///< seam allowance (mm)
  double miter_limit = 2;                           ///< of the allowance's corners
  std::optional<double> grain_deg = std::nullopt;   ///< grain angle in each piece's own frame
  std::optional<double> sheet_width_mm = std::nullopt;  ///< nest on a sheet this wide (none: no nesting)
  double spacing_mm = NestOptions{}.spacing_mm;     ///< nesting: least distance between cut lines
  bool mirror_pieces = false;                       ///< nesting: pieces may be mirrored (NestOptions::allow_mirror)
};

struct PatternLayout {
  Flattening flat;                  ///< `f` with the charts placed for the pattern
  std::optional<NestResult> nest;   ///< the nesting, when a sheet width was given
};

/// `f` re-placed for its pattern: nest_pieces on the sheet when opts.sheet_width_mm is set (its
/// errors: InvalidInput naming a piece wider than the sheet, ...); else, for a flattening in mm with
/// a positive allowance, allowance_layout; else `f` as it is. Only the charts' placements change.
PatternLayout pattern_layout(const Flattening& f, const PatternLayoutOptions& opts = {});

}  // namespace unfurl
