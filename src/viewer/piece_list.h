#pragma once
/// The pieces the user asked for, as an editable list (no ImGui, no GL): each picked initial curve
/// with its own left and right thresholds, in the order they are flattened, plus whether the rest of
/// the surface is covered by the automatic rule. flatten_pieces (grids) and flatten_mesh_pieces
/// (meshes) turn it into pieces.
#include <optional>
#include <string>
#include <vector>

#include "core/flatten/flattening.h"
#include "core/flatten/grid/pieces.h"
#include "core/flatten/mesh/mesh_curve.h"

namespace unfurl::viewer {

/// One picked piece: its initial curve and growth limits.
struct PieceSpec {
  InitialCurve curve;                   ///< on a built-in surface: the isoparametric
  std::optional<MeshCurve> mesh_curve;  ///< on a mesh file: the vertex path or points (then `curve` is unused)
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

/// The same for a curve on a mesh: -1 when a curve with the same text (describe_mesh_curve) is in it.
int add_piece(PieceList& list, const MeshCurve& curve, const GrowOptions& grow);

/// The text of piece k's curve as the reports write it ("u=3", "v:1,2,3"); "" when k is out of range.
std::string describe_piece_curve(const PieceList& list, int k);

/// A curve's text shortened for the panels: unchanged up to `max` characters, else its first two and
/// last entries with the count, e.g. "v:12,13,...,80 (57 vertices)" or "p:1,2,3/...,4,5,6 (5 points)".
std::string short_curve_text(const std::string& text, size_t max = 28);

/// Removes piece k; false (no change) when k is out of range.
bool remove_piece(PieceList& list, int k);

/// Makes automatic piece k of a result (k >= specs.size(), chart k of `flat`) an explicit one with the
/// automatic thresholds, so it can be edited (an isoparametric on a grid, a vertex path "v:..." on a
/// mesh); false when k is not an automatic piece.
bool pin_piece(PieceList& list, const Flattening& flat, int k);

/// The options of flatten_pieces / flatten_mesh_pieces for the list: the isoparametrics in `curves`
/// and the mesh curves in `mesh_curves`, per-curve thresholds in order, auto_cover, rule and the
/// automatic thresholds; `progress` (may be null) is passed through. (A list mixing both kinds gives
/// curve_grow a length the piece drivers refuse.)
PiecesOptions pieces_options(const PieceList& list, Progress* progress = nullptr);

}  // namespace unfurl::viewer
