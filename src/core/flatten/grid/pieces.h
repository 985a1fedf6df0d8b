#pragma once
/// The piece driver (Bennis et al. 1991, section 2.1 step I): flatten a piece around an
/// initial curve, then repeat on the unprocessed region until the whole surface, or a requested
/// part, is covered; then lay the pieces out without overlap in one texture space and build the
/// textured mesh (step II), with vertices on a seam split (one texture coordinate per piece).
///
/// Automatic choice of the initial curve, which the paper leaves to future work, by one of two rules:
/// - LeastGeodesicCurvature: the isoparametric (of either family) with the smallest mean |k_g| over
///   its free range. A curve with k_g = 0 is a geodesic and flattens to a straight line with no
///   error (section 3.1), so growth around it starts with the least distortion and reaches furthest.
/// - LargestPiece: grow a piece around every candidate (or an evenly spaced subset) and keep the
///   one covering the most free quads: a greedy approach to the fewest pieces.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/flatten/flattening.h"
#include "core/flatten/grid/grid_piece.h"
#include "core/flatten/mesh/mesh_curve.h"
#include "core/flatten/mesh/mesh_parallels.h"
#include "core/flatten/progress.h"

namespace unfurl {

/// A grid method: develops one piece around a u-family curve within the free quads.
using DevelopFn =
    std::function<GridPiece(const SampledGrid&, const InitialCurve&, const QuadMask&, const GrowOptions&)>;

enum class AutoRule { LeastGeodesicCurvature, LargestPiece };

struct PiecesOptions {
  std::vector<InitialCurve> curves;        ///< explicit initial curves, flattened in order
  std::vector<MeshCurve> mesh_curves;      ///< on meshes: explicit initial curves (mesh_pieces.h), in order
  bool auto_cover = true;                  ///< afterwards, cover every free quad with automatic curves
  AutoRule rule = AutoRule::LargestPiece;  ///< fewest pieces in practice (bench/README.md)
  GrowOptions grow;
  /// On meshes: what plays the parallel curves and transversals (mesh_parallels.h).
  ParallelsRule parallels = ParallelsRule::Marching;
  std::optional<IndexRect> part;  ///< only flatten quads inside this index rectangle
  /// Only flatten the free quads of this mask (nu x nv of the grid): a trimmed CAD face leaves the
  /// quads outside its trim out (cad/face_grid.h). Unset: every quad.
  std::optional<QuadMask> free_quads;
  int max_candidates = 24;  ///< LargestPiece: candidates tried per family and piece
  /// Growth limits of each explicit curve, same length as `curves` (meshes: `mesh_curves`; empty:
  /// `grow` for every one);
  /// automatic curves use `grow`.
  std::vector<GrowOptions> curve_grow;
  /// Optional hook: checked before each piece (throws Cancelled), fraction = share of quads covered
  /// (of the free quads at the start), 1 on return. Not owned.
  Progress* progress = nullptr;
};

/// Pieces covering the free quads, in the order they were made, each expressed on g itself
/// (v-family pieces transposed back). `probe`, when given, is a cheaper developer that grows the same
/// rectangle as `develop` (e.g. the development without its relaxation); LargestPiece sizes its
/// candidates with it. Throws InvalidInput for curves outside the grid or already flattened, for
/// curve_grow of another length than curves, or for free_quads of another size than the grid; Cancelled when
/// opts.progress is cancelled.
std::vector<GridPiece> flatten_pieces(const SampledGrid& g, const DevelopFn& develop, const PiecesOptions& opts = {},
                                      const DevelopFn& probe = {});

/// The initial curve the rule picks among the free quads of mask (nullopt when none is free);
/// `develop` sizes the candidates of LargestPiece.
std::optional<InitialCurve> choose_initial_curve(const SampledGrid& g, const QuadMask& mask, const DevelopFn& develop,
                                                 const PiecesOptions& opts);

/// Mean |geodesic curvature| (1/mm) of the curve C_i. over j in [j0, j1]: the discrete turning
/// angle at each interior point between its chords projected onto the tangent plane, divided by
/// the mean length of the two chords (the Lemma of section 3.1). Infinite for a curve collapsed to
/// a point (no chord of positive length), which cannot serve as an initial curve.
double mean_geodesic_curvature(const SampledGrid& g, int i, int j0, int j1);

/// The identity of a sampled grid for chart ids (charts/identity.h): its size and every sample.
std::uint64_t grid_identity(const SampledGrid& g);

/// A grid piece as a chart (charts/chart.h): V = the grid points of its rectangle (local rows as
/// piece.P), F = the two triangles of each quad (section 2.1, triangulate_grid's order) without
/// triangles having two coincident corners, UV = P (the piece's own frame), FUV = F, source_vertex =
/// the welded grid vertex (grid_weld_map), curve_error = the metric of the curve closing each
/// triangle's strip on the side away from the initial curve (Cr, eq. 1, or C(C_i.) of section 4.1),
/// figures from the piece; placement identity. faces_id from the grid and rectangle; id adds the
/// method, `options_id` (the method's options, 0 for none) and the initial curve.
Chart grid_chart(const SampledGrid& g, const GridPiece& piece, const std::string& method, std::uint64_t options_id,
                 std::uint64_t grid_id);
/// Same with the weld map given (one per grid, shared by its pieces).
Chart grid_chart(const SampledGrid& g, const Eigen::VectorXi& weld, const GridPiece& piece, const std::string& method,
                 std::uint64_t options_id, std::uint64_t grid_id);

/// The Flattening of grid pieces: one chart each (grid_chart), laid out by layout_charts, assembled
/// over the welded grid vertices (assemble_flattening).
Flattening grid_flattening(const SampledGrid& g, const std::vector<GridPiece>& pieces, const std::string& method,
                           std::uint64_t options_id = 0);

}  // namespace unfurl
