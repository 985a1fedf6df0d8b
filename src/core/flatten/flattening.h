#pragma once
/// The result every flattening method returns: a list of charts (charts/chart.h: each piece's own
/// triangles, flat coordinates, placement and figures), the source's vertices they index, and a few
/// figures derived from the charts by assemble_flattening (charts/assemble_flattening.h). The whole
/// textured mesh that analysis and export read (the 3D mesh with the placed flat coordinates as
/// per-corner texture coordinates) is not stored: assembled_mesh computes it from the charts when
/// asked, so a chart's mesh has one CPU copy, its own. Flat coordinates are in millimetres for
/// distance-preserving methods, so a checkerboard of square size s is laid by uv / s;
/// `uv_scale_is_physical` is false where they are not.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/flatten/charts/chart.h"
#include "core/flatten/charts/seam_match_report.h"
#include "core/mesh/tri_mesh.h"

namespace unfurl {

struct Flattening {
  std::string method;
  std::vector<Chart> charts;  ///< the pieces, in the order the method made them
  bool uv_scale_is_physical = true;
  std::vector<std::string> notes;  ///< the method's remarks (each chart has its own: all_notes joins them)

  /// #V x 3, mm: the source's vertices, the rows the charts' source_vertex index (vertices in no chart
  /// included, so that the assembled mesh keeps the source's vertex numbering).
  MatrixX3d source_V;

  // Derived from `charts` by assemble_flattening; nothing else writes them. Per-triangle arrays follow
  // the triangles of assembled_mesh: each chart's in chart order.
  Eigen::VectorXi piece;  ///< #F chart index of each triangle, 0..num_pieces-1
  /// #F, grid piece methods only (else empty): each chart's curve_error, in chart order.
  Eigen::VectorXd curve_error;
  int num_pieces = 0;     ///< charts.size()
  int iterations = 0;     ///< the most iterations of any chart
  bool converged = true;  ///< every chart met its stopping rule

  /// Set by match_seams (charts/match_seams.h, the methods' --match-seams); empty otherwise.
  std::optional<SeamMatchReport> seam_match;
};

/// The whole textured mesh of `f`, computed from its charts (not stored): V = f.source_V; F = each
/// chart's F through its source_vertex, in chart order; UV = each chart's UVs moved by its placement,
/// FUV accordingly. When the charts share no source vertex and each has one UV per vertex (FUV = F: a
/// mesh method's result), UV has one row per source vertex and FUV = F (a vertex in no chart gets UV
/// 0); otherwise the charts' UV rows are concatenated, so vertices on a seam get one UV per chart.
/// Costs a pass over every chart: callers that read it several times keep one copy.
TriMesh assembled_mesh(const Flattening& f);

/// assembled_mesh of `f` with every mirrored chart (ChartPlacement::mirror) placed unmirrored: the mesh
/// the distortion is measured on, so that a piece the nesting mirrored on purpose (its triangles
/// clockwise in the layout) is not counted as flipped. Every other figure is the same: a reflection
/// keeps lengths, angles and areas.
TriMesh unmirrored_mesh(const Flattening& f);

}  // namespace unfurl
