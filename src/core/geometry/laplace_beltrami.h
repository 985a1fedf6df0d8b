#pragma once
/// The discrete Laplace-Beltrami operators of Lawonn 2014, section 2.5.4:
/// combinatorial, uniform (Taubin), Floater's mean value, cotangent (MacNeal) and Belkin's.
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// Which weights w_ij define the operator.
enum class LaplaceWeights {
  combinatorial,  ///< w_ij = 1 on edges: keeps (Sym), (Loc), (Pos); violates (Lin)
  uniform,        ///< w_ij = 1 / N(i), N(i) the number of neighbours: keeps (Loc), (Pos); violates (Lin)
                  ///< and, where neighbouring valences differ, (Sym)
  mean_value,     ///< w_ij = (tan(delta_ij/2) + tan(gamma_ij/2)) / |p_i - p_j|: keeps (Loc), (Pos),
                  ///< (Lin) at interior vertices; violates (Sym)
  cotangent,      ///< w_ij = cot(alpha_ij) + cot(beta_ij): keeps (Sym), (Loc), (Lin); violates (Pos)
                  ///< where the angles opposite an edge sum to more than pi
  belkin,         ///< w_ij = 1/(4 pi t^2) sum_{faces k at j} A_k/3 exp(-|p_i - p_j|^2 / (4 t)) over all
                  ///< vertices j: keeps (Pos); violates (Loc) (and (Sym) where vertex areas differ)
};

/// Tunables of laplace_beltrami (only Belkin's operator has any).
struct LaplaceOptions {
  /// Belkin's kernel time t (the h of the seed's formula), mm^2; 0: the squared mean edge length.
  double belkin_t = 0;
  /// Pairs whose kernel exp(-d^2/(4t)) is below this are dropped, so the matrix stays sparse
  /// (in (0, 1)); the truncation radius is sqrt(4 t ln(1/cutoff)).
  double belkin_cutoff = 1e-4;
};

/// The operator as a sparse #V x #V matrix L with L_ij = w_ij (j != i) and L_ii = -sum_j w_ij, so
/// (L phi)_i = sum_j w_ij (phi_j - phi_i), the generalized formula of section 2.5.4 (no area
/// normalisation: divide row i by 2 A_i, see voronoi_area.h, for the cotangent approximation of the
/// smooth operator; mesh_curvature.h does). Angles alpha_ij, beta_ij are opposite edge ij, delta_ij
/// and gamma_ij are at p_i next to edge ij (the seed's Fig. 8); a boundary edge has one of each.
/// Throws InvalidInput for an empty mesh, non-finite coordinates, an index out of range, a degenerate
/// triangle, or Belkin options that are negative, non-finite or out of range.
Eigen::SparseMatrix<double> laplace_beltrami(const TriMesh& mesh, LaplaceWeights weights,
                                             const LaplaceOptions& options = {});

/// Name of the weights ("combinatorial", "uniform", "mean_value", "cotangent", "belkin").
const char* to_string(LaplaceWeights weights);

}  // namespace unfurl
