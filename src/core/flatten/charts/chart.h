#pragma once
/// A chart (a piece): the unit of every flattening result. A method makes it once, with its own
/// triangles and flat coordinates, and it travels to the end unchanged: the layout only sets its
/// placement, the renderer uploads it once per identity and moves it by its placement, export writes
/// it as one piece of the pattern. A Flattening (flattening.h) is a list of charts plus their layout.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/analysis/distortion.h"
#include "core/flatten/charts/chart_curve.h"
#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// Where a chart lies in the layout: p_layout = R(rotation) M p_own + translation, rotation in radians
/// counter-clockwise, M = diag(-1, 1) when mirrored (a reflection across the own frame's y axis,
/// applied before the rotation) and the identity otherwise, translation in the chart's UV units (mm
/// for distance-preserving methods). A mirrored chart's triangles turn clockwise in the layout.
struct ChartPlacement {
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();
  double rotation = 0;
  bool mirror = false;

  /// R(rotation) M: the linear part of the placement.
  Eigen::Matrix2d linear() const;
  /// The rows of `P` (#points x 2, own frame) in the layout. Exactly P + translation when rotation is 0
  /// and the chart is not mirrored.
  MatrixX2d apply(const MatrixX2d& P) const;
  Eigen::Vector2d apply(const Eigen::Vector2d& p) const;
};

/// What the method reports about one chart. For piece-growing grid methods (Bennis, Dewez and
/// Lenoir 1991, sections 2-4): the initial curve and the grid rectangle it grew to, the method's
/// metric of every curve of the piece parallel to the initial one (Cr of eq. 1, or C(C_i.) of
/// section 4.1 for relax), and the mean dispersion Dsp of each relaxation iterate (section 4.2).
struct ChartFigures {
  std::string method;                    ///< the method that made the chart
  std::string name;                      ///< what the cut calls the piece ("sole"); empty: none
  ChartCurve initial_curve;              ///< none, an isoparametric or a vertex path (text: describe_chart_curve)
  bool automatic = false;                ///< initial curve chosen by the automatic rule
  /// Unit direction of the initial curve's flat image in the chart's own frame: the chord (first to
  /// last point) on grid pieces, the least-squares direction of its points on mesh pieces
  /// (curve_flat_direction.h); zero for a chart without one. The pattern's default grain line
  /// (pattern/grain_line.h).
  Eigen::Vector2d curve_direction = Eigen::Vector2d::Zero();
  int i0 = 0, i1 = -1, j0 = 0, j1 = -1;  ///< grid rectangle, inclusive (grid piece methods; else i1 = -1)
  std::string metric;                    ///< "Cr", "C(C_i.)", or empty
  std::vector<double> curve_metric;      ///< one per curve of the initial curve's family, in index order
  std::vector<double> dispersion;        ///< Dsp of iterates 0..iterations, mm^2 (relax only)
  std::vector<double> curve_dispersion;  ///< final Dsp along each curve, as curve_metric (relax only)
  int iterations = 0;                    ///< iterative methods: iterations done
  bool converged = true;                 ///< iterative methods: stopping rule met
  bool diverged = false;                 ///< iterative methods: diverged (the best iterate was kept)
  bool over_threshold = false;           ///< grid piece methods: the piece's one strip is above its threshold
  /// Automatic pieces (auto_pieces.h): the most area-weighted mean isometric distortion max(d_p, 1/d_q)
  /// the piece was cut under (--max-distortion); infinity for every other chart.
  double max_distortion = std::numeric_limits<double>::infinity();
  /// That mean after --match-seams re-solved the piece (match_seams.h) when it is above
  /// max_distortion, else 0: the match kept, and reported as an over_threshold problem.
  double matched_distortion = 0;
  /// What --match-seams did to the piece (match_seams.h): None when it has no seam side (or matching
  /// was off); Matched when its seams meet the goal (within SeamMatchOptions::goal_mm and goal_rel of
  /// their matched lengths); Partial when the re-solve folded the piece and only a fold-free share of
  /// it was taken; Kept when none could be (the method's flat coordinates). Partial and Kept pieces
  /// whose seams miss the goal are seams_unmatched problems (check_flattening.h).
  enum class SeamMatch { None, Matched, Partial, Kept };
  SeamMatch seam_match = SeamMatch::None;
  /// The share s of the re-solve taken, U = U_method + s (U_resolved - U_method) (1: all of it; a
  /// fold-free re-solve from there may have moved the piece further: seam_mismatch says where it ended).
  double seam_match_step = 0;
  /// The largest | flat length - matched length | of a seam of this piece (the sum of its sides on
  /// the seam against the sum of their targets) after matching, mm and as a share of the seam's 3D length.
  double seam_mismatch_mm = 0, seam_mismatch_rel = 0;
  double ms = 0;                         ///< time the method spent on this chart (0: not measured)
  std::vector<std::string> notes;        ///< the method's remarks on this chart
  /// Azariadis and Sapidis 2005 indices of the chart's triangles, measured in the layout's units
  /// (area-normalised methods: with the whole flattening's one factor); set by measure_charts.
  DistortionSummary distortion;
};

/// A chart: its triangles on the source surface, its own flat coordinates, its placement, its figures
/// and a stable identity.
struct Chart {
  /// Identity of what made the chart (source, method, options, initial curve, faces): two charts
  /// with the same id have the same mesh, UVs included. Stable across runs.
  std::uint64_t id = 0;
  /// Identity of its triangles alone (source and faces): same faces_id, same V, F and FUV, other UVs.
  std::uint64_t faces_id = 0;
  /// V (#local vertices x 3, mm, positions on the source), F (local), UV (own frame), FUV (local).
  TriMesh mesh;
  std::vector<int> source_vertex;  ///< local vertex -> vertex row of the source (its welded vertex)
  Eigen::VectorXd
      curve_error;  ///< #F: Bennis' per-curve error of each triangle's strip (grid piece methods; else empty)
  ChartPlacement placement;
  ChartFigures figures;
};

/// The bounding box of a chart's UVs in its own frame (empty for no UV).
Eigen::AlignedBox2d own_bounds(const Chart& c);

}  // namespace unfurl
