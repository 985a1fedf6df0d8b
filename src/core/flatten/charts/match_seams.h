#pragma once
/// Seams that can be sewn: every chart of a flattening re-solved so that the sides of every seam (a
/// run of surface edges on the outlines of two charts, or of one chart twice) have equal flat lengths
/// edge by edge and the seam its 3D length: equal arc lengths at every point along both sides (the
/// notches of a pattern meet), and a length that sews onto the surface's (Bennis 1991, section 5).
///
/// The re-solve is the as-rigid-as-possible energy of the chart's triangles (Liu et al. 2008, eq. 3;
/// mesh/arap.h) with one more term per seam side, a group of its own in the one local/global solver
/// (energy/local_global.h):
///
///   E(U) = sum_t sum_k cot(theta_k^t) |(u_a - u_b) - R_t (x_a - x_b)|^2
///        + W sum_{seam sides s} |(u_a - u_b) - R_s (l_s, 0)|^2,
///
/// l_s the side's target (its edge's sides' mean flat length in the method's result, scaled on its seam
/// to the seam's 3D length), R_s its own rotation: the local step turns (l_s, 0) along the side, so the
/// second sum is W sum_s (|u_a - u_b| - l_s)^2, a penalty on length alone that lets the seam bend (as
/// boundary-first flattening prescribes boundary lengths, Sawhney and Crane 2017, there exactly and
/// conformally). W is `weight` times the chart's mean |cot|. A moderate W converges in a few hundred
/// iterations but leaves each side off its target by about its force over W; so, as an augmented
/// Lagrangian method updates its multipliers, each of up to `rounds` solves moves the targets by what
/// the last one missed (l_s += l_s* - |u_a - u_b|, l_s* the true target), until every side is within
/// `tolerance` of l_s*. It starts from the method's flat points, so a flattening whose seams already
/// match and whose triangles are isometric is its fixed point.
/// Each round stops when E falls by less than round_tolerance m^2 of itself (m the worst relative
/// miss of a side when the round starts, between energy_tolerance and 1e-4): a round far from its
/// targets needs no exact minimum, only the next targets (an inexact augmented Lagrangian; Nocedal
/// and Wright, Numerical Optimization, 2nd ed., section 17.4, Algorithm 17.4 tightens its tolerance
/// likewise), which halves the local/global iterations (bench/README.md, "Seams that match").
/// A matched piece is never returned folded. A re-solve with more flipped or degenerate triangles or
/// outline crossings than the method's (check_flattening.h) is not used as it is: the largest share s
/// of it, U_method + s (U_resolved - U_method) (the re-solve turned onto the method's frame), before
/// any triangle positive in the method's chart reaches zero area (0.9 of the first such zero, Smith
/// and Schaefer 2015, section 4.1, energy/flip_free_step.h; halved until the piece checks as well as
/// the method's) is the start of a fold-free re-solve: the same energy minimised by the flip-free
/// L-BFGS (energy/flip_free_lbfgs.h), whose every step keeps every triangle positive, with the same
/// rounds. The piece then says how far its seams are from their matched lengths
/// (ChartFigures::seam_match, Matched within goal_mm and goal_rel, else Partial; Kept when s is 0 and
/// nothing moved): a Partial or Kept piece is a seams_unmatched problem, and the report lists it.
/// An automatic piece (auto_pieces.h) whose re-solve has a mean isometric distortion above the
/// --max-distortion it was cut under (ChartFigures::max_distortion) keeps the match and says so:
/// ChartFigures::matched_distortion, SeamMatchReport::over_max_distortion, an over_threshold problem.
#include "core/flatten/flattening.h"

namespace unfurl {

/// The registry's --match-seams (every method that makes pieces, catmull aside) and its tunables.
struct SeamMatchOptions {
  bool match = false;              ///< re-solve the charts (flatten_grid, flatten_mesh, flatten_cut, last regions)
  double weight = 100;             ///< W over the chart's mean |cot| weight
  int rounds = 8;                  ///< solves at most per chart, each with targets moved by what the last missed
  double tolerance = 1e-5;         ///< stop when every seam side is this share of its target off it
  int max_iterations = 1000;       ///< local/global iterations at most per solve
  double energy_tolerance = 1e-9;  ///< a solve stops when E falls by less than this share (the tightest)
  /// A round stops when E falls by less than round_tolerance m^2 (m: its start's worst relative miss),
  /// clamped to [energy_tolerance, 1e-4]; 0: energy_tolerance in every round.
  double round_tolerance = 3;
  int fold_free_iterations = 2000;  ///< flip-free L-BFGS iterations at most per round of a fold-free re-solve
  double goal_mm = 0.2;             ///< a piece's seams are matched within this of their matched lengths, mm
  double goal_rel = 0.005;          ///< and within this share of the seam's 3D length
};

/// `f` with every chart that has a seam side re-solved as above, the charts laid out again
/// (layout_charts: no overlap) and reassembled; seam_match says what changed (seams and distortion
/// before and after, charts kept or partly matched; each chart's ChartFigures::seam_match). Charts without a seam side keep their flat coordinates. Throws
/// InvalidInput when f's flat coordinates are not lengths (uv_scale_is_physical false).
Flattening match_seams(const Flattening& f, const SeamMatchOptions& opts = {});

}  // namespace unfurl
