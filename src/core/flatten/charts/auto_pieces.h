#pragma once
/// Automatic pieces: any triangle mesh (closed, with holes, of higher genus, in several parts, with
/// non-manifold edges or vertices) cut into disc-shaped charts that a one-piece method
/// (piece_flattener.h: LSCM, ARAP, ...) flattens each without a flipped triangle, without the piece
/// overlapping itself, and under a distortion threshold; the charts are laid out without overlap
/// (layout_charts). Design (docs/auto_pieces.md), from what D-Charts (Julius, Kraevoy and Sheffer
/// 2005), Lévy et al. 2002 (section 5, charts) and xatlas do, none copied:
///
/// 1. Parts: the faces joined across manifold, consistently oriented edges (disc_growth.h). A part
///    that is already a disc is first tried whole (a disc that flattens cleanly stays one piece).
/// 2. Segmentation of the other parts (and of discs that fail): discs grown one after another from
///    seeds taken in breadth-first order, cheapest triangle first by D-Charts' planarity
///    (1 - n_t . N_R) plus compactness (distance from the seed over the region's equal-area radius),
///    only while the triangle's normal stays within the normal cone (max_normal_angle) of the region's
///    mean normal, and only while the region stays a disc (the test of disc_growth.h).
/// 3. Check and split: each chart is flattened by the given method and checked as a result is
///    (check_flattening: flipped, degenerate, self-overlapping, non-finite) and against the threshold
///    on its area-weighted mean isometric distortion max(d_p, 1/d_q) (Azariadis and Sapidis 2005, the
///    d_p, d_q of eq. 25's affine map; distortion.h). A chart that fails is split in two discs grown
///    from its two farthest-apart triangles (the first capped at half its area and at one face less
///    than the whole), the rest covered by further discs; each child has fewer faces than its parent,
///    and a single triangle is laid out exactly (an isometry, never flipped), so splitting ends.
/// 4. Merge: neighbouring charts, longest shared seam first, are joined when the union is still a
///    disc and still passes step 3 (D-Charts' merge of adjacent charts), for fewer pieces and less seam.
///
/// Non-manifold input is handled by a documented rule instead of refused: an edge with three or
/// more triangles, or whose two triangles run along it in the same direction, is never crossed by a
/// chart (it becomes a seam), and a chart never holds two fans of one vertex (the disc test), so a
/// non-manifold vertex is split between charts. Nothing is lost: every face lies in exactly one chart.
#include <cstdint>
#include <string>
#include <vector>

#include "core/flatten/charts/piece_flattener.h"
#include "core/flatten/flattening.h"

namespace unfurl {

/// Options of automatic pieces (the registry's --pieces and --max-distortion of lscm and arap).
struct AutoPiecesOptions {
  /// automatic: the pieces above; one: the method's one piece per connected part, refusing closed
  /// parts and non-discs and returning folds as they come (reported as problems).
  enum class Mode { Automatic, One };
  Mode mode = Mode::Automatic;
  /// The most area-weighted mean isometric distortion max(d_p, 1/d_q) a piece may have (>= 1; inf:
  /// split only what folds or overlaps).
  double max_distortion = 1.04;
  double max_normal_angle = 0.8;  ///< segmentation's normal cone half-angle, radians (about 46 degrees)
  bool merge = true;              ///< step 4
  /// Step 4 flattens unions of at most this many times the mesh's faces in all (its cost bound).
  double merge_budget = 4;
};

/// What auto_pieces did, beside its result.
struct AutoPiecesResult {
  Flattening flattening;
  int parts = 0;        ///< connected parts (through crossable edges)
  int whole_discs = 0;  ///< parts kept as one piece
  int grown = 0;        ///< charts grown by the segmentation
  int splits = 0;       ///< charts split because they failed the check
  int merges = 0;       ///< merges done
  int flattenings = 0;  ///< calls of the piece flattener
};

/// Automatic pieces of `mesh` flattened by `flatten_piece` (see above). Result: V and F of `mesh`,
/// one chart per piece (charts' own UVs in mm, FUV per chart: seams are split UVs), laid out by
/// layout_charts; chart ids from the mesh, `method` and `options_id`; figures.method = method;
/// notes with the counts. Throws InvalidInput naming the element for an empty mesh, an index
/// outside V, a non-finite vertex, or options out of range (max_distortion < 1, max_normal_angle
/// outside (0, pi]). Never throws for topology: every mesh gets pieces.
AutoPiecesResult auto_pieces(const TriMesh& mesh, const std::string& method, const PieceFlattener& flatten_piece,
                             const AutoPiecesOptions& opts = {}, std::uint64_t options_id = 0);

/// auto_pieces(...).flattening.
Flattening flatten_auto_pieces(const TriMesh& mesh, const std::string& method, const PieceFlattener& flatten_piece,
                               const AutoPiecesOptions& opts = {}, std::uint64_t options_id = 0);

/// The exact flat image of face 0 of `mesh` (an isometry into the plane, counter-clockwise: never
/// flipped): #V x 2, vertices in no face 0. A zero-area triangle is laid on a line.
MatrixX2d exact_triangle_uv(const TriMesh& mesh);

}  // namespace unfurl
