#pragma once
/// Conversion between the pattern's polygons (mm, doubles) and Clipper's integer paths, and the
/// polygon operations built on them (area of an intersection).
#include <clipper.hpp>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// Clipper units per millimetre: 1e5 (10 nm), far below any drawing resolution and far inside
/// Clipper's 62-bit coordinate range for sheets of kilometres.
inline constexpr double kClipperScale = 1e5;

/// The rows of `P` (mm) as a Clipper path.
ClipperLib::Path to_clipper(const MatrixX2d& P);
/// A Clipper path as rows in mm.
MatrixX2d from_clipper(const ClipperLib::Path& p);

/// Area (mm^2) of the intersection of the regions `a` and `b` (each a list of closed polygons, filled
/// by the non-zero rule): 0 for regions that do not overlap, however close their boxes.
double intersection_area(const std::vector<MatrixX2d>& a, const std::vector<MatrixX2d>& b);

}  // namespace unfurl
