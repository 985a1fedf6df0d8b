#pragma once
/// The relaxation technique of 000_90d0bafb10e25640.txt, section 4: a development that keeps the
/// geodesic curvature in both directions (section 4.1, Figure 10), then a relaxation that moves every
/// point to the centroid of its twelve angle-preserver candidates until the mean dispersion stops
/// changing (section 4.2, Figure 11). An energy-based relaxation with a stated, monotonically
/// decreasing energy is offered beside the paper's centroid rule (relax_energy.h).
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
///
/// Grid methods work on u-family initial curves (grid_piece.h); transpose the grid for v curves.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/flatten/grid/grid_piece.h"
#include "core/flatten/progress.h"
#include "core/mesh/tri_mesh.h"
#include "core/surface/sampled_grid.h"

namespace unfurl {

struct RelaxOptions {
  /// Centroid: the paper's rule (section 4.2). Energy: the local/global minimisation of relax_energy.h.
  enum class Relaxation { Centroid, Energy };
  /// How the centroid rule updates the points of iteration n:
  /// Jacobi (the paper's): P^n_ij = c_ij(P^(n-1)), every candidate from iteration n-1;
  /// Damped: P^n_ij = (1 - omega) P^(n-1)_ij + omega c_ij(P^(n-1));
  /// GaussSeidel: in place, row by row (local row order), each centroid from the newest points.
  enum class Update { Jacobi, Damped, GaussSeidel };

  Relaxation relaxation = Relaxation::Centroid;
  Update update = Update::Jacobi;
  double omega = 0.5;  ///< Damped only, in (0, 1]
  /// Centroid stopping rule of section 4.2: stop after iteration n >= 2 when
  /// |Dsp_n - Dsp_(n-1)| / Dsp_n < variation_threshold, Dsp_n the mean dispersion of the clusters
  /// that gave iterate n (so Dsp_n = RelaxResult::dispersion[n-1]). 0 never stops early.
  double variation_threshold = 1e-3;
  int max_iterations = 100;  ///< 0: return the piece unrelaxed (histories still filled)
  /// Centroid divergence rule: iteration n diverges when the dispersion of iterate n is not finite or
  /// exceeds divergence_factor times the lowest dispersion seen so far, or when the dispersion has
  /// risen divergence_patience iterations in a row (0 disables the latter). The best iterate (lowest
  /// dispersion) is returned with converged = false. Infinity disables the factor test. (The centroid
  /// map has no stable fixed point: linearised at an exact development, Jacobi multiplies the
  /// checkerboard mode by -4/3 per iteration, and every rule amplifies smooth diagonal shear slowly;
  /// see bench/README.md, "Relaxation study (issue 3)".)
  double divergence_factor = 2.0;
  int divergence_patience = 5;
  /// Energy stopping rule: stop when (E_(n-1) - E_n) <= energy_tolerance * E_n.
  double energy_tolerance = 1e-6;
  /// Optional hook, checked before every centroid iteration (throws Cancelled). Not owned.
  const Progress* progress = nullptr;
};

/// Outcome of relax_piece. Histories have one entry per iterate 0..piece.iterations of the returned
/// run (entry 0 is the input piece); after a divergence they run up to the diverging iterate.
struct RelaxResult {
  GridPiece piece;                 ///< relaxed piece: same rect, P of the returned iterate
  std::vector<double> dispersion;  ///< mean dispersion Dsp of each iterate (mean_dispersion), mm^2
  std::vector<double> edge_error;  ///< mean relative edge-length error of each iterate (piece_edge_error)
  std::vector<double> energy;      ///< Energy only: E of relax_energy.h of each iterate (dimensionless)
  bool diverged = false;
  int best_iteration = 0;  ///< iterate returned (== piece.iterations unless diverged)
};

/// The section 4.1 development only, no relaxation: the initial curve C_i0. over j in [from, to] with
/// its geodesic curvature kept (develop_curve_geodesic), then curves C_i. to the left (i < i0) one by
/// one, then to the right, each scanned from its central point j_c = (j1 + j2) / 2 outwards to both
/// ends (j_c..j2, then j_c-1..j1); P_ij is the centroid of all candidates (see above) whose neighbour
/// and reference are already processed: the piece so far, and the points of C_i. between j_c and
/// M_ij (each half sees only its own side, so a surface symmetric about C_.jc develops
/// symmetrically). If none exists, P_ij is the angle preserver's point from its neighbour on the
/// previous curve (the cross angle of section 3.4).
/// Growth on a side stops before the first curve whose metric C(C_i.) (section 4.1) exceeds that side's
/// threshold, or whose strip of quads is not free in mask:
///   C(C_i.) = 1 / (2I + J) * ( sum_{k=j1}^{j2-1} e(M_ik, M_ik+1)
///                            + sum_{k between i0 and i} (e(M_kj1, M_k+1j1) + e(M_kj2, M_k+1j2)) ),
///   e(A, B) = |d(A, B) - d(P_A, P_B)| / d(A, B), I = |i - i0|, J = j2 - j1;
/// zero-length chords (collapsed rows) are left out of the sums and of the count 2I + J. As in
/// grow_piece, when neither first strip passes, the one with the smaller metric is kept with a note.
/// curve_metric holds C(C_i.) per curve. Throws InvalidInput for a v-family curve, a curve outside the
/// grid, an empty range, or negative/NaN thresholds.
GridPiece develop_centroid(const SampledGrid& g, const InitialCurve& c, const QuadMask& mask, const GrowOptions& grow);

/// Relaxes the flat points of a piece of g (section 4.2, or the energy of relax_energy.h when
/// opts.relaxation is Energy). Centroid: iteration n replaces every P_ij by the centroid of its (up to
/// twelve) candidates, computed from iteration n-1 (opts.update chooses Jacobi, Damped, Gauss-Seidel),
/// and stops by the rule of RelaxOptions::variation_threshold (converged = true), or when
/// max_iterations is reached (converged = false, last iterate, note "max iterations reached"), or on
/// divergence (converged = false, diverged = true, best iterate, note "diverged at iteration n").
/// A dispersion already below (1e-9 * mean edge length)^2 counts as converged (developable
/// surfaces). piece.iterations is the number of iterations done. Throws InvalidInput when the rect
/// is outside g, P has the wrong size, or an option is out of range.
RelaxResult relax_piece(const SampledGrid& g, const GridPiece& piece, const RelaxOptions& opts = {});

/// Section 4 in full: develop_centroid followed by relax_piece (RelaxResult::piece).
GridPiece develop_relax(const SampledGrid& g, const InitialCurve& c, const QuadMask& mask, const GrowOptions& grow,
                        const RelaxOptions& opts = {});

/// Mean dispersion of section 4.2: Dsp = (1/N) sum_ij Dsp(P_ij), Dsp(P_ij) = (1/m) sum_k |c_k - c|^2
/// over the m candidates c_k of M_ij inside the piece and their centroid c; points without a
/// candidate count 0 but are counted in N. mm^2.
double mean_dispersion(const SampledGrid& g, const GridPiece& piece);

/// Dsp(P_ij) of section 4.2 at every point of the piece (local rows, as piece.P), mm^2: the mean
/// squared distance of M_ij's candidates to their centroid; 0 where the point has no candidate. Its
/// mean is mean_dispersion.
Eigen::VectorXd point_dispersion(const SampledGrid& g, const GridPiece& piece);

/// Per curve C_i. of the piece (i0..i1), the mean of point_dispersion along it, mm^2: where in the
/// piece the relaxation left its angle constraints most in conflict.
std::vector<double> curve_dispersion(const SampledGrid& g, const GridPiece& piece);

/// Mean relative edge-length error |d(P_a, P_b) - d(M_a, M_b)| / d(M_a, M_b) over the sides of the
/// triangles of piece_mesh, interior edges counted from both sides: the edge_length_error.mean of
/// summarize_distortion(piece_mesh(g, piece)) while no flat triangle degenerates. A one-row piece
/// (no triangles) uses its grid edges, zero-length ones left out.
double piece_edge_error(const SampledGrid& g, const GridPiece& piece);

/// The triangle sides piece_edge_error measures, precomputed for many iterates: local rows a, b and
/// the 3D length of each side (interior edges twice).
struct PieceEdges {
  std::vector<int> a, b;
  std::vector<double> len;  ///< mm
  double mean_len = 0;      ///< mm
};
PieceEdges piece_edges(const SampledGrid& g, const IndexRect& rect);
/// piece_edge_error of flat points P (#points x 2) over precomputed sides.
double piece_edge_error(const PieceEdges& e, const MatrixX2d& P);

/// The piece as a TriMesh: V = the grid points of rect (local rows), F = the two triangles per quad of
/// triangulate_grid ({M_i-1j-1, M_ij-1, M_i-1j}, {M_i-1j, M_ij-1, M_ij}) without triangles having two
/// coincident corners, UV = P, FUV = F. For summarize_distortion.
TriMesh piece_mesh(const SampledGrid& g, const GridPiece& piece);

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

}  // namespace unfurl
