#pragma once
/// Distortion figures of a whole flattening, from the per-triangle d_p, d_q of affine_distortion.h:
/// the homogeneity indices and aspect ratio of Azariadis and Sapidis 2005 (eqs. 36, 37), flipped and
/// degenerate counts, area-weighted means and maxima of the usual distortion energies, and the
/// relative edge-length error. Degenerate triangles are counted and left out of every statistic; a
/// statistic with no triangle (or edge) to measure is NaN (null in JSON reports), never a value that
/// looks like a result (a conformal distortion of 0 is outside its range [1, inf)).
#include <string>
#include <vector>

#include "core/analysis/affine_distortion.h"
#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// Mean (area-weighted) and maximum of a per-triangle measure.
struct MeanMax {
  double mean = 0, max = 0;
};

struct DistortionSummary {
  double uv_scale = 1;          ///< factor applied to the UVs before measuring
  std::string scale_rule;       ///< "physical (mm)" or "area-normalised"
  double area3d = 0;            ///< surface area, mm^2
  double area_flat = 0;         ///< flat area after scaling, mm^2 (flipped triangles count positive)
  double min_dp = 0, max_dp = 0, min_dq = 0, max_dq = 0;
  double homogeneity_p = 0;     ///< min d_p / max d_p
  double homogeneity_q = 0;     ///< min d_q / max d_q
  double homogeneity = 0;       ///< h = min(d_p d_q) / max(d_p d_q), eq. 36
  double aspect_ratio = 0;      ///< r = min d_p / max d_q, eq. 37
  int triangles = 0, flipped = 0, degenerate = 0;
  MeanMax conformal;            ///< d_p / d_q (1 = angle preserving)
  MeanMax area;                 ///< max(d_p d_q, 1 / (d_p d_q)) (1 = area preserving)
  MeanMax isometric;            ///< max(d_p, 1 / d_q) (1 = isometry)
  MeanMax symmetric_dirichlet;  ///< d_p^2 + d_q^2 + d_p^-2 + d_q^-2 (4 = isometry)
  MeanMax edge_length_error;    ///< | |ab| - |AB| | / |AB| over edges (mean unweighted)
};

struct DistortionOptions {
  /// false: measure the UVs as they are (millimetres). true: first scale them by one global factor
  /// that makes the flat area equal the surface area (for methods with an arbitrary scale).
  bool normalise_area = false;
};

/// The summary of `mesh`'s flattening given by its UVs. Throws InvalidInput without UVs.
DistortionSummary summarize_distortion(const TriMesh& mesh, const DistortionOptions& opts = {});
/// Same, from per-triangle fields already computed with affine_distortion(mesh, scale).
DistortionSummary summarize_distortion(const TriMesh& mesh, const AffineDistortion& d, double uv_scale);

/// One summary per piece k in [0, num_pieces): the triangles f with piece[f] == k, measured against
/// the UVs scaled by the one global factor of `opts` (so pieces of one flattening stay comparable).
/// Throws InvalidInput if piece has not one entry per triangle or an entry outside [0, num_pieces).
std::vector<DistortionSummary> summarize_pieces(const TriMesh& mesh, const Eigen::VectorXi& piece, int num_pieces,
                                                const DistortionOptions& opts = {});

/// The factor sqrt(3D area / flat area) that makes the flat area equal the surface area.
double area_normalising_scale(const TriMesh& mesh);

}  // namespace unfurl
