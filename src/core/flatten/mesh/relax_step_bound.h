#pragma once
/// The step bound of the mesh relaxation (mesh_relax.h): how far a local/global step may go before it
/// folds the piece. A relaxed minimum of the piece energy can fold: on libcgal-demo's meshes the ones
/// that did almost all pulled the piece's outline across itself (a piece grown round a bump closes
/// its gap), a few flipped triangles. The bound keeps every iterate free of both, so a relaxation
/// that meets the fold is held there instead of being thrown away for an early iterate.
#include <array>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// The fold bound's area share: no face's flat area falls under this share of its floor area (the
/// smaller of its 3D area and its area in the start).
inline constexpr double kFoldBoundShare = 0.1;

/// The step length t in [0, 1] that keeps every face of `faces` (rows of U, counter-clockwise in U)
/// above its area floor along U + s (U_try - U), 0 <= s <= t: the smallest root in (0, 1] of each
/// face's signed area minus its floor, a quadratic in s, times 0.9 (so that faces stay strictly
/// above their floors), or 1 where no face reaches its floor. A face already at or under its floor
/// (degenerate in the start) may not shrink further: 0 where the step shrinks it at once, else the
/// root where its area comes back to what it is at U.
/// `limiting`, when given, is set to the face (index into faces) whose root or floor set a t < 1, or -1.
double fold_free_step(const MatrixX2d& U, const MatrixX2d& U_try, const std::vector<std::array<int, 3>>& faces,
                      const std::vector<double>& area_floor, int* limiting = nullptr);

/// Whether two segments of `outline` (pairs of rows of U) that share no end cross properly (interiors
/// crossing, as check_flattening counts self-overlap: beyond 1e-12 of the product of their lengths).
/// A sweep over the segments sorted by their smallest x. The first crossing found fills `pair` (the
/// two segments' ends) when given.
bool outline_crosses(const MatrixX2d& U, const std::vector<std::array<int, 2>>& outline,
                     std::array<int, 4>* pair = nullptr);

/// The bound for one piece: its faces (rows of the piece's points), the area floors (kFoldBoundShare
/// of min(3D area, area in U0)) and its outline (edges of one face of the piece).
class RelaxStepBound {
 public:
  /// faces: the piece's faces as rows of U0 in the mesh's corner order; area3d: their 3D areas. The
  /// faces are reordered counter-clockwise by the orientation of U0 (the sum of signed areas).
  RelaxStepBound(const std::vector<std::array<int, 3>>& faces, const std::vector<double>& area3d, const MatrixX2d& U0);

  /// The largest admissible t in [0, 1] from U towards U_try: fold_free_step, then halved (up to 10
  /// times) while the outline at U + t (U_try - U) crosses itself; 0 when it still does.
  double operator()(const MatrixX2d& U, const MatrixX2d& U_try);

  /// What shortened the last shortened step: "area" or "outline"; empty before any.
  const char* last_reason() const { return reason_; }
  /// The ends of the two outline segments that crossed at the shortest step tried last (when
  /// last_reason() is "outline"): the contact that holds the relaxation.
  const std::array<int, 4>& last_crossing() const { return crossing_; }
  /// The corners of the face whose area floor shortened the last step shortened by area (when
  /// last_reason() is "area"): the triangle that holds the relaxation.
  const std::array<int, 3>& last_floor_face() const { return floor_face_; }
  /// The rows that hold the relaxation at the last shortened step: last_crossing() for "outline",
  /// last_floor_face() for "area" (-1 entries are none).
  std::array<int, 4> last_contact() const;

 private:
  std::vector<std::array<int, 3>> faces_;
  std::vector<double> floor_;
  std::vector<std::array<int, 2>> outline_;
  MatrixX2d trial_;
  const char* reason_ = "";
  std::array<int, 4> crossing_{-1, -1, -1, -1};
  std::array<int, 3> floor_face_{-1, -1, -1};
};

}  // namespace unfurl
