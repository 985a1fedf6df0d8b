#pragma once
/// A sewing pattern made from a flattening: every piece at true scale in millimetres with its cut
/// line (seam allowance), sewing line (the flat outline), name, grain line and notches, the seams
/// between pieces with their flat and surface lengths, and a 100 mm check square; the geometry that
/// the SVG, PDF and DXF writers (pattern_file.h) draw. Read from the charts and their placements.
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "core/flatten/flattening.h"
#include "core/pattern/pattern_seams.h"
#include "core/pattern/seam_allowance.h"
#include "core/pattern/seam_notches.h"

namespace unfurl {

struct PatternOptions {
  double allowance_mm = 0;          ///< seam allowance (the cut line's distance from the sewing line)
  double miter_limit = 2;           ///< corners of the cut line reach at most this many allowances
  std::optional<double> grain_deg = std::nullopt;  ///< grain angle in each piece's own frame; default: grain_line.h
  double notch_spacing_mm = 50;     ///< notches every about this much along each seam, and at its ends
  double check_square_mm = 100;     ///< side of the check square
  double margin_mm = 10;            ///< free border around the drawing
};

struct PatternPiece {
  std::string name;                  ///< the cut's name of the piece ("sole"), else "piece K" (1-based)
  std::vector<OutlineLoop> outline;  ///< the sewing line: the chart's flat outline (piece_outline.h)
  std::vector<MatrixX2d> cut;        ///< the cut line (seam_allowance.h); the outline without allowance
  Eigen::Vector2d grain_from, grain_to;  ///< grain line across the piece through its centroid (mm)
  double flat_area = 0;              ///< area of the chart's flat triangles (mm^2)
  double cut_area = 0;               ///< area inside the cut line (mm^2)
  /// Placed mirrored (ChartPlacement::mirror, nesting with NestOptions::allow_mirror): outline, cut
  /// line, grain and marks are the mirror image of the chart's own frame; cut it face down.
  bool mirrored = false;
};

/// The name drawn on a piece: its name, with " (mirrored)" after it for a mirrored piece.
std::string piece_label(const PatternPiece& piece);

struct Pattern {
  std::vector<PatternPiece> pieces;   ///< one per chart, in chart order
  std::vector<PatternSeam> seams;     ///< pattern_seams of the outlines
  std::vector<SeamNotches> notches;   ///< one per seam
  Eigen::AlignedBox2d check_square;   ///< placed below the pieces (mm, layout frame)
  Eigen::AlignedBox2d bounds;         ///< everything drawn, margin included (mm, layout frame, y up)
  double allowance_mm = 0;
  /// Pairs of pieces whose cut lines overlap in this layout (polygon intersection): a pattern that
  /// cannot be cut as laid out. Empty for a good one.
  std::vector<std::pair<int, int>> overlapping_cuts;
};

/// The pattern of the placed charts of `f` (their own meshes and placements, not f.mesh). Throws
/// InvalidInput for a flattening whose flat coordinates are not millimetres (uv_scale_is_physical
/// false: a pattern needs true scale), for one without charts, and for options out of range (negative
/// allowance, miter limit below 1, non-positive notch spacing or check square).
Pattern make_pattern(const Flattening& f, const PatternOptions& opts = {});

/// "sole: 361.9 mm, interior: 382.6 mm (surface 362.6 mm)": the seam's two flat lengths and its
/// surface length, with the pieces' names, to one decimal.
std::string seam_text(const Pattern& p, const PatternSeam& s);

}  // namespace unfurl
