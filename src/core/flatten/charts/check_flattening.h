#pragma once
/// The self-check every flattening goes through before anyone sees it: what is wrong with the result,
/// found by measuring the result itself, not by trusting the method's own flags alone. A result that
/// looks fine and is not (folded triangles, pieces lying on each other, a relaxation that ran away,
/// nothing at all) is the worst failure a flattening tool can have, so every command, the demo and
/// the viewer show these problems, and `--strict` turns any of them into an exit code.
///
/// What is checked, on the whole textured mesh (flattening.h) and the charts' figures:
/// - empty: no triangle at all;
/// - non_finite: NaN or infinite flat coordinates;
/// - flipped: triangles whose flat image has the opposite orientation of the surface (the affine map
///   of Azariadis and Sapidis 2005, eq. 25, with a negative determinant);
/// - degenerate: triangles of positive surface area collapsed to (almost) zero flat area;
/// - self_overlap: the outline of one piece crosses itself (a pole fan or a fold that wraps over the
///   piece without flipping a triangle);
/// - overlap: two pieces of the layout cross or lie one inside the other;
/// - diverged / not_converged: an iterative method ran away (its best iterate was kept) or stopped at
///   its iteration limit before its stopping rule held;
/// - over_threshold: a grid piece whose one strip is above the metric threshold asked for, or an
///   automatic piece that --match-seams left above --max-distortion (ChartFigures::matched_distortion);
/// - seams_unmatched: a piece whose seams --match-seams could not match without folding it (partly
///   matched or kept as the method made it, ChartFigures::seam_match), with how far they still miss.
#include <string>
#include <vector>

#include "core/flatten/flattening.h"

namespace unfurl {

struct Problem {
  enum class Kind { Empty, NonFinite, Flipped, Degenerate, SelfOverlap, Overlap, Diverged, NotConverged, OverThreshold,
                    SeamsUnmatched };
  Kind kind = Kind::Empty;
  int piece = -1;     ///< chart index; -1: the whole result
  long long count = 0;  ///< how many: triangles, coordinates, crossings, pieces, iterations
  std::string what;   ///< one line without the location, e.g. "4 flipped triangles"

  /// "piece 2: 4 flipped triangles" (or just `what` for the whole result).
  std::string text() const;
};

/// The report name of a kind: "empty", "non_finite", "flipped", "degenerate", "self_overlap",
/// "overlap", "diverged", "not_converged", "over_threshold", "seams_unmatched".
const char* problem_kind_name(Problem::Kind kind);

/// Tolerances of check_flattening.
struct CheckOptions {
  /// A triangle is degenerate when its flat area is below this share of its surface area (both in
  /// the result's units, the flat side scaled by the result's own flat/surface area ratio when
  /// !uv_scale_is_physical).
  double degenerate_area_ratio = 1e-10;
};

/// Every problem of `f`, in order: the whole result first, then piece by piece. An empty list is a
/// result that passed. Cost: one pass over the triangles and a grid-hashed pass over the outline.
std::vector<Problem> check_flattening(const Flattening& f, const CheckOptions& opts = {});

}  // namespace unfurl
