#pragma once
/// The centroid candidates of the relaxation technique of Bennis, Vezien and Igelsias 1991,
/// section 4 (Figures 10-11), precomputed as a stencil for the sweeps of the relaxation (relax.h).
///
/// Candidates. For a point M_ij and a grid neighbour M_kl of it, kl in {i-1 j, i j+1, i+1 j, i j-1},
/// the three angles of Figure 10 are kept by the angle preserver (angle_preserver.h) with one of three
/// reference points M_r of M_kl: the two neighbours of M_kl across the line M_kl M_ij (cross angles
/// theta1, theta2, facing M_ij) and the neighbour of M_kl beyond it on that line (theta3, the geodesic
/// curvature at M_kl of the curve through M_kl and M_ij):
///   P^r_kl(M_ij) = angle_preserver(M_r, M_kl, M_ij, n_kl, P_r, P_kl).
/// A candidate exists when M_kl and M_r are both available (processed, or inside the piece). It is left
/// out when its reference is degenerate: M_r coincides with M_kl in the tangent plane at M_kl, or
/// P_r coincides with P_kl while M_ij does not coincide with M_kl (both within 1e-9 of the grid's size,
/// the coincidence tolerance of triangulate_grid). So collapsed rows at a pole give no NaN.
#include <Eigen/Core>
#include <vector>

#include "core/flatten/grid/grid_piece.h"
#include "core/mesh/tri_mesh.h"
#include "core/surface/sampled_grid.h"

namespace unfurl {

/// The candidate stencil of a piece, precomputed for relaxation sweeps: for every local point, its
/// candidates in one contiguous array, CSR-indexed by `start` (#points + 1). Each candidate names its
/// neighbour kl and the grid edge {kl, r} to its reference, edge 2a (a, a + nj) or 2a + 1 (a, a + 1)
/// for local rows a, with d_edge = (P_b - P_a) / |P_b - P_a| its unit direction from the lower row a
/// to the higher b. Candidate value: P_kl + x1 d_edge + x2 d_edge^perp (perp = turned +90 degrees);
/// x is the angle-preserver frame coordinates of M_ij at M_kl, negated when r is the higher row.
struct CentroidStencil {
  struct Candidate {
    int kl = 0;    ///< local row of the neighbour
    int edge = 0;  ///< edge {kl, r}
    double x1 = 0, x2 = 0;
  };
  int ni = 0, nj = 0;
  double tolerance = 0;  ///< coincidence tolerance on flat points, mm
  std::vector<int> start;
  std::vector<Candidate> cand;
};

/// Scratch space of the sweeps (unit edge directions, 2 per point): allocated by the first sweep
/// that gets it, then reused, so that repeated sweeps allocate nothing.
struct CentroidScratch {
  std::vector<double> dir;
};

/// The stencil of the whole rect of a piece (every neighbour and reference inside rect).
CentroidStencil centroid_stencil(const SampledGrid& g, const IndexRect& rect);

/// One Jacobi (omega = 1) or damped sweep: Q_p = (1 - omega) P_p + omega c_p(P) for every local point
/// (P_p where p has no candidate). Returns the mean dispersion of P. P and Q are #points x 2 and
/// distinct. The edge directions are computed once per sweep (2 square roots per point).
double centroid_sweep(const CentroidStencil& s, const MatrixX2d& P, MatrixX2d& Q, CentroidScratch& scratch,
                      double omega = 1.0);
/// Same with its own scratch (one allocation per call).
double centroid_sweep(const CentroidStencil& s, const MatrixX2d& P, MatrixX2d& Q, double omega = 1.0);

/// One Gauss-Seidel sweep in place, local row order, each centroid from the newest points (the edge
/// directions at a point are refreshed as soon as it moves). Returns the mean of the dispersions met
/// while updating (each point's cluster at the time it moved).
double centroid_sweep_in_place(const CentroidStencil& s, MatrixX2d& P, CentroidScratch& scratch);

/// Dsp(P_p) of section 4.2 (dispersion.h) of every local point p under flat points P (#points x 2):
/// the mean squared distance of p's candidates to their centroid, 0 where p has none. The stencil
/// form of point_dispersion; its mean is the dispersion centroid_sweep returns.
Eigen::VectorXd centroid_dispersion(const CentroidStencil& s, const MatrixX2d& P);

}  // namespace unfurl
