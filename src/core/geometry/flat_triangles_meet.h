#pragma once
/// Whether two flat triangles of one piece overlap, exactly: the test a growing piece makes before it
/// takes a face (mesh_growth.cpp), so that the piece it returns never overlaps itself in the plane.
/// Corners shared by index (a vertex both faces hold) may meet; nothing else may, not even by a
/// rounding-sized sliver, which check_flattening.h would count as an outline crossing.
#include <Eigen/Core>
#include <array>

namespace unfurl {

using FlatTriangle = std::array<Eigen::Vector2d, 3>;

/// Whether the counter-clockwise triangles t and u (their corners' vertex indices ti and ui) meet
/// anywhere but at the corners they share by index:
/// - none or one shared corner: two edges with four distinct corners meet (cross or touch), or a
///   corner of one that the other does not hold lies in or on the other;
/// - two shared corners (a shared edge): the third corners are not strictly on opposite sides of it;
/// - three shared corners: always (the same face twice).
/// Conservative where rounding decides: a corner on a line counts as touching it.
bool flat_triangles_meet(const FlatTriangle& t, const std::array<int, 3>& ti, const FlatTriangle& u,
                         const std::array<int, 3>& ui);

}  // namespace unfurl
