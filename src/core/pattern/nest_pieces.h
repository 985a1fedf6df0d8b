#pragma once
/// Nesting: the pieces of a pattern laid on a sheet (a roll of fabric or leather) of a given width,
/// each with its grain line along the sheet's length (rotated by 180 degrees where that packs better,
/// mirrored only when asked), without overlap, as a new layout of the charts (flatten/charts/place_charts.h).
#include <optional>
#include <vector>

#include "core/flatten/flattening.h"

namespace unfurl {

struct NestOptions {
  double sheet_width_mm = 0;        ///< across the sheet (the layout's x); the length runs along y
  double spacing_mm = 5;            ///< least distance between two cut lines; half of it to the sheet's sides
  double allowance_mm = 0;          ///< seam allowance: the cut line nested is the outline offset by it
  double miter_limit = 2;           ///< of the allowance's corners (seam_allowance.h)
  std::optional<double> grain_deg = std::nullopt;  ///< grain angle in each piece's own frame; default: grain_line.h
  double column_mm = 1;             ///< width of the columns of the skyline (the placement resolution)
  /// Also try each piece mirrored (ChartPlacement::mirror, its grain still along the sheet), for
  /// material without a face side or cut face down; that nesting is kept only when its sheet is
  /// shorter than the one without mirroring. Off: no piece is mirrored.
  bool allow_mirror = false;
};

struct NestResult {
  std::vector<ChartPlacement> placements;  ///< one per chart: grain along +y or -y of the layout
  double sheet_width_mm = 0;
  double sheet_length_mm = 0;              ///< from y = 0 to the top of the highest piece (spacing/2 included)
  double used_percent = 0;                 ///< area inside the cut lines over width x length, percent
  int overlapping_pairs = 0;               ///< pairs whose cut lines overlap (polygon intersection): 0
};

/// Nests the charts of `f` (mm) bottom-left on a skyline: pieces by decreasing cut area, each turned so
/// that its grain points along +y or -y (the one of the two that lies lower, then further left; with
/// allow_mirror a second nesting also tries each of the two mirrored, an unmirrored one on a tie, and
/// is returned when its sheet is shorter), its
/// cut line grown by spacing/2 and dropped at the column offset where it comes to rest lowest; the
/// result is checked pairwise by polygon intersection (overlapping_pairs; overlapping_regions.h).
/// Throws InvalidInput for a sheet width that is not positive, a negative spacing, a flattening not
/// in mm, and a piece wider with its grain along the sheet than the sheet (naming the piece and both
/// widths).
NestResult nest_pieces(const Flattening& f, const NestOptions& opts);

}  // namespace unfurl
