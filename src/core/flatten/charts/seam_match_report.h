#pragma once
/// What matching the seams (match_seams.h) did to a flattening: the seams' flat lengths against
/// their 3D lengths and the distortion, before and after, as the report and the viewer show them.
#include <vector>

#include "core/analysis/distortion.h"

namespace unfurl {

/// The seams and the distortion of one flattening (before or after matching).
struct SeamFigures {
  int seam_sides = 0;             ///< chart outline sides on a seam (a seam edge has one per side)
  double max_side_error_mm = 0;   ///< max over seams of | a side's flat length - the seam's 3D length |, mm (a bound)
  double max_side_error_rel = 0;  ///< the same over the seam's 3D length
  MeanMax area, conformal, isometric;  ///< of the whole flattening (Azariadis and Sapidis 2005; distortion.h)
};

struct SeamMatchReport {
  SeamFigures before, after;
  std::vector<int> kept;  ///< charts left as the method made them (no fold-free share of the re-solve)
  /// Charts only partly matched (ChartFigures::seam_match Partial: their seams miss the goal, mostly
  /// because fully matched they fold); reported as seams_unmatched problems, as the kept ones.
  std::vector<int> partial;
  std::vector<int> fold_free;  ///< charts whose re-solve folded and that the fold-free re-solve gave (matched or not)
  /// Re-solved automatic pieces now above the --max-distortion they were cut under (their
  /// ChartFigures::matched_distortion; reported as over_threshold problems): the match is kept.
  std::vector<int> over_max_distortion;
  int iterations = 0;     ///< the most local/global iterations of a re-solved chart
  bool converged = true;  ///< every re-solved chart met the stopping rule
  double ms = 0;          ///< time spent matching, layout included
};

}  // namespace unfurl
