#pragma once
/// The pieces the user asked for, as an editable list (no ImGui, no GL): each picked initial curve
/// with its own left and right thresholds, in the order they are flattened, plus whether the rest of
/// the surface is covered by the automatic rule. flatten_pieces turns it into pieces.
#include <string>
#include <vector>

#include "core/flatten/flattening.h"
#include "core/flatten/grid/pieces.h"

namespace unfurl::viewer {

/// One picked piece: its initial curve and growth limits.
struct PieceSpec {
  InitialCurve curve;
  GrowOptions grow;
};

struct PieceList {
  std::vector<PieceSpec> specs;  ///< picked curves, flattened first, in order
  bool auto_cover = true;        ///< afterwards, cover the free quads with automatic curves
  AutoRule rule = AutoRule::LargestPiece;
  GrowOptions auto_grow;  ///< thresholds of the automatic pieces
};

/// Parses "u=I" or "v=J" into a whole-range curve; false for anything else.
bool parse_curve_name(const std::string& text, InitialCurve& out);

/// True when both name the same isoparametric (family and index; ranges ignored).
bool same_curve(const InitialCurve& a, const InitialCurve& b);

/// Appends a picked curve with `grow` and returns its index; returns -1 and leaves the list as it is
/// when the curve is already in it.
int add_piece(PieceList& list, const InitialCurve& curve, const GrowOptions& grow);

/// Removes piece k; false (no change) when k is out of range.
bool remove_piece(PieceList& list, int k);

/// Makes automatic piece k of a result (k >= specs.size(), chart k of `flat`) an explicit one with the
/// automatic thresholds, so it can be edited; false when k is not an automatic piece.
bool pin_piece(PieceList& list, const Flattening& flat, int k);

/// The options of flatten_pieces for the list: curves and per-curve thresholds in order, auto_cover,
/// rule and the automatic thresholds; `progress` (may be null) is passed through.
PiecesOptions pieces_options(const PieceList& list, Progress* progress = nullptr);

}  // namespace unfurl::viewer
