#pragma once
/// The result every flattening method returns: the 3D mesh with flat coordinates as per-corner
/// texture coordinates, the piece each triangle belongs to, and the method's own convergence
/// figures. Flat coordinates are in millimetres for distance-preserving methods, so a checkerboard
/// of square size s is laid by uv / s; `uv_scale_is_physical` is false where they are not.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// What a piece-growing grid method reports about one of its pieces, in the terms of
/// 000_90d0bafb10e25640.txt: the initial curve and grid rectangle it grew to, the method's metric of
/// every curve of the piece parallel to the initial one (Cr of eq. 1, or C(C_i.) of section 4.1 for
/// relax), and the mean dispersion Dsp of each relaxation iterate (section 4.2, relax only).
struct PieceFigures {
  std::string initial_curve;          ///< e.g. "u=12 j=0-40" (family, index, range along it)
  int i0 = 0, i1 = -1, j0 = 0, j1 = -1;  ///< grid rectangle, inclusive
  std::string metric;                 ///< "Cr" or "C(C_i.)"
  std::vector<double> curve_metric;   ///< one per curve of the initial curve's family, in index order
  std::vector<double> dispersion;     ///< Dsp of iterates 0..iterations, mm^2 (relax only)
  std::vector<double> curve_dispersion;  ///< final Dsp along each curve, as curve_metric (relax only)
  int iterations = 0;
  bool converged = true;
  int triangles = 0;                  ///< triangles of the piece in Flattening::mesh
};

struct Flattening {
  std::string method;
  TriMesh mesh;             ///< V (3D, mm), F, UV (flat, mm), FUV; seams are split UVs
  Eigen::VectorXi piece;    ///< #F piece index of each triangle, 0..num_pieces-1
  /// #F, grid methods only (else empty): the method's own metric of the curve parallel to the initial
  /// one that closes the triangle's strip, on the side away from the initial curve (Cr, eq. 1 of
  /// 000_90d0bafb10e25640.txt, or C(C_i.) of section 4.1 for relax): Bennis' per-curve error.
  Eigen::VectorXd curve_error;
  int num_pieces = 0;
  bool uv_scale_is_physical = true;
  int iterations = 0;       ///< iterative methods: iterations done (0 otherwise)
  bool converged = true;    ///< iterative methods: stopping rule met
  std::vector<PieceFigures> piece_figures;  ///< grid piece methods: one per piece (else empty)
  std::vector<std::string> notes;  ///< method remarks for the report (e.g. "diverged, best iterate kept")
};

}  // namespace unfurl
