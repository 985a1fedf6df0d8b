#pragma once
/// One flattened piece of a sampled grid, the unit the grid methods of Bennis et al. 1991
/// work in: a rectangle of grid indices grown around an initial curve, with a flat point P_ij for
/// every grid point in it, and the distortion metric of each curve it contains.
///
/// Grid methods are written for initial curves of the u family, C_i. = {u = u_i, j in [j0, j1]};
/// the piece driver (pieces.h) handles the v family by transposing the grid (transpose_grid).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/flatten/grid/initial_curve.h"
#include "core/mesh/tri_mesh.h"
#include "core/surface/sampled_grid.h"

namespace unfurl {

/// Rectangle of grid indices, inclusive: i in [i0, i1], j in [j0, j1].
struct IndexRect {
  int i0 = 0, i1 = -1, j0 = 0, j1 = -1;
  int ni() const { return i1 - i0 + 1; }
  int nj() const { return j1 - j0 + 1; }
  bool contains(int i, int j) const { return i >= i0 && i <= i1 && j >= j0 && j <= j1; }
};

/// Runs of grid neighbours inside `r` that are one surface point (a row or column collapsed onto a
/// pole; samples within coincidence_tolerance(g), joined along i and along j): for every point of r,
/// in local row-major order (i - r.i0) * r.nj() + (j - r.j0), the local index of the first point of its
/// run (itself when alone). Only neighbours join, so the two ends of a periodic direction stay apart.
std::vector<int> pole_runs(const SampledGrid& g, const IndexRect& r);

/// Which quads of the grid are still free. Quad (i, j), 1 <= i < nu, 1 <= j < nv, has the corners
/// (i-1..i, j-1..j). Pieces grow only over free quads ("the current curve belongs to an already
/// developed region", section 2.1).
struct QuadMask {
  int nu = 0, nv = 0;
  std::vector<unsigned char> taken;  ///< (nu-1)*(nv-1), row (i-1)*(nv-1) + (j-1)

  static QuadMask all_free(int nu, int nv);
  bool is_free(int i, int j) const { return !taken[static_cast<size_t>((i - 1) * (nv - 1) + (j - 1))]; }
  void take(int i, int j) { taken[static_cast<size_t>((i - 1) * (nv - 1) + (j - 1))] = 1; }
  /// True iff every quad between curves C_(i-1). and C_i. in rows j0+1..j1 is free.
  bool strip_free(int i, int j0, int j1) const;
  int free_count() const;
};

/// Growth limits of a piece: separate thresholds on the left (i < index) and right (i > index)
/// of the initial curve, compared with the method's per-curve distortion metric.
struct GrowOptions {
  double threshold_left = 0.05;
  double threshold_right = 0.05;
  /// Meshes only (mesh_growth.h, step 4): the most isometric distortion max(d_p, 1/d_q) a face of a
  /// grown piece may take, >= 1 (infinity: no bound). The grid methods do not read it.
  double max_face_isometric = 4;
};

/// A flattened piece: P has one row per grid point of `rect`, local row (i - i0) * nj + (j - j0).
struct GridPiece {
  InitialCurve curve;  ///< the initial curve, in the grid the piece was computed on
  IndexRect rect;
  MatrixX2d P;                       ///< flat points, mm
  std::vector<double> curve_metric;  ///< metric of each curve C_i. of rect, i0..i1 (0 for the initial one)
  int iterations = 0;                ///< relaxation iterations (relax only)
  /// relax only: mean dispersion Dsp (section 4.2 of Bennis et al. 1991, mm^2) of each
  /// iterate 0..iterations (entry 0 is the development before relaxation); empty for other methods.
  std::vector<double> dispersion;
  /// relax only: Dsp of the final iterate averaged along each curve C_i. of rect (i0..i1), mm^2.
  std::vector<double> curve_dispersion;
  bool converged = true;
  bool diverged = false;        ///< relax only: the relaxation diverged (the best iterate was kept)
  bool over_threshold = false;  ///< no strip met its threshold: the minimum strip was kept above it
  std::vector<std::string> notes;
  std::string metric = "Cr";  ///< name of curve_metric: "Cr" (eq. 1) or "C(C_i.)" (section 4.1, relax)
  bool automatic = false;     ///< the initial curve was chosen by the automatic rule (set by flatten_pieces)
  double ms = 0;              ///< time of the development (and relaxation), set by flatten_pieces

  int local(int i, int j) const { return (i - rect.i0) * rect.nj() + (j - rect.j0); }
  Eigen::Vector2d p(int i, int j) const { return P.row(local(i, j)).transpose(); }
};

/// Mean and maximum of a piece's per-curve metric (GridPiece::curve_metric, the initial curve's 0
/// included) over its finite entries; both 0 when there is none.
struct CurveMetricSummary {
  double mean = 0, max = 0;
};
CurveMetricSummary summarize_curve_metric(const std::vector<double>& metric);

/// Cr(C_i.) of equation (1): mean relative chord-length error along the curve C_i. over j in
/// [j0, j1], sum_j |d(M_ij, M_ij+1) - d(P_ij, P_ij+1)| / d(M_ij, M_ij+1) / (N - 1), with P given for
/// the whole grid (nu*nv x 2). Zero-length chords (collapsed rows) are left out of sum and count.
double curve_error_cr(const SampledGrid& g, const MatrixX2d& P, int i, int j0, int j1);

/// The grid with u and v exchanged (M'_ji = M_ij) and normals negated, so that x_u' x x_v' keeps
/// pointing along the new normals; used to grow pieces around v-family curves.
SampledGrid transpose_grid(const SampledGrid& g);
/// A piece computed on transpose_grid(g), expressed on g: indices swapped back and x mirrored so
/// the flat image keeps the orientation of g's triangles.
GridPiece transpose_piece(const GridPiece& p);
QuadMask transpose_mask(const QuadMask& m);

}  // namespace unfurl
