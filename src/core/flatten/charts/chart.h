#pragma once
/// A chart (a piece): the unit of every flattening result. A method makes it once, with its own
/// triangles and flat coordinates, and it travels to the end unchanged: the layout only sets its
/// placement, the renderer uploads it once per identity and moves it by its placement, export writes
/// it as one piece of the pattern. A Flattening (flattening.h) is a list of charts plus their layout.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/analysis/distortion.h"
#include "core/flatten/charts/chart_curve.h"
#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// Where a chart lies in the layout: p_layout = R(rotation) p_own + translation, rotation in radians
/// counter-clockwise, translation in the chart's UV units (mm for distance-preserving methods).
struct ChartPlacement {
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();
  double rotation = 0;

  /// The rows of `P` (#points x 2, own frame) in the layout. Exactly P + translation when rotation is 0.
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
  /// Unit chord of the initial curve's flat image (first to last point) in the chart's own frame;
  /// zero for a chart without one. The pattern's default grain line (pattern/grain_line.h).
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
