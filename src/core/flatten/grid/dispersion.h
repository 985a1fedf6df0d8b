#pragma once
/// The dispersion of section 4.2 of Bennis, Vezien and Igelsias 1991: how far the centroid
/// candidates of each point (centroid_stencil.h) lie from their centroid, the quantity whose
/// variation stops the relaxation (relax.h). Each function throws InvalidInput when the piece's rect
/// is outside g or P has the wrong size or is not finite.
#include <Eigen/Core>
#include <vector>

#include "core/flatten/grid/grid_piece.h"
#include "core/surface/sampled_grid.h"

namespace unfurl {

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

}  // namespace unfurl
