#pragma once
/// Issue 5: re-flattening one piece should upload only that piece. The viewer keeps one GPU buffer
/// per piece (render::PlacedMesh); this decides, CPU side and without GL, what each piece of a new
/// flattening needs, given the pieces the GPU holds.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/flatten/piece_meshes.h"

namespace unfurl::viewer {

struct PieceUpload {
  enum class Kind {
    keep,        ///< a held buffer has these triangles and these UVs up to a translation: reuse, moved by shift
    rewrite_uv,  ///< a held buffer has these triangles with other UVs: rewrite its UVs in place
    upload,      ///< no held buffer has these triangles: upload a new one
  };
  Kind kind = Kind::upload;
  int held = -1;                                       ///< keep, rewrite_uv: index into `held`
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();     ///< keep: next UVs = held UVs + shift
};

/// One entry per piece of `next`: keep when some held piece is a translated copy of it (within
/// `tol`, mm), else rewrite_uv when one has the same triangles, else upload. Each held piece serves at
/// most one new piece. Pieces are matched by content, not by index, so deleting a piece keeps the
/// buffers of the others.
std::vector<PieceUpload> plan_piece_uploads(const std::vector<const PieceMesh*>& held,
                                            const std::vector<PieceMesh>& next, double tol);

/// The translation tolerance the viewer uses: 1e-9 times the larger of 1 and the largest |UV|
/// coordinate of `next` (mm), far below a pixel and above the rounding of a layout offset.
double translation_tolerance(const std::vector<PieceMesh>& next);

/// One line for the status panel, e.g. "uploaded 1 of 3 pieces (496 faces), UVs rewritten 0, moved
/// 2, unchanged 0", or "unchanged" when every piece is kept where it was.
std::string describe_uploads(const std::vector<PieceUpload>& plan, const std::vector<PieceMesh>& next);

}  // namespace unfurl::viewer
