// The exact overlap test of two flat triangles (flat_triangles_meet.h): corners shared by index may
// meet, nothing else may, down to slivers far below any share of the triangles' size.
#include "core/geometry/flat_triangles_meet.h"

#include <gtest/gtest.h>

namespace unfurl {
namespace {

FlatTriangle tri(double ax, double ay, double bx, double by, double cx, double cy) {
  return {Eigen::Vector2d(ax, ay), Eigen::Vector2d(bx, by), Eigen::Vector2d(cx, cy)};
}

TEST(FlatTrianglesMeet, ApartTrianglesDoNotMeetAndASliverOverlapDoes) {
  const FlatTriangle t = tri(0, 0, 1, 0, 0, 1);
  EXPECT_FALSE(flat_triangles_meet(t, {0, 1, 2}, tri(2, 0, 3, 0, 2, 1), {3, 4, 5}));
  // u's corner 1e-12 inside t's long side: a sliver no shrinking by a share of the size would see.
  EXPECT_TRUE(flat_triangles_meet(t, {0, 1, 2}, tri(0.5 - 1e-12, 0.5 - 1e-12, 2, 1, 1, 2), {3, 4, 5}));
  // ... and 1e-12 outside it: apart.
  EXPECT_FALSE(flat_triangles_meet(t, {0, 1, 2}, tri(0.5 + 1e-12, 0.5 + 1e-12, 2, 1, 1, 2), {3, 4, 5}));
  // Touching at a corner that is not shared by index counts as meeting.
  EXPECT_TRUE(flat_triangles_meet(t, {0, 1, 2}, tri(1, 0, 2, 0, 2, 1), {3, 4, 5}));
  // One inside the other, no edge crossing.
  EXPECT_TRUE(flat_triangles_meet(tri(0, 0, 10, 0, 0, 10), {0, 1, 2}, tri(1, 1, 2, 1, 1, 2), {3, 4, 5}));
}

TEST(FlatTrianglesMeet, ASharedEdgeMeetsOnlyWhenTheThirdCornersAreOnOneSide) {
  const FlatTriangle t = tri(0, 0, 1, 0, 0, 1);
  EXPECT_FALSE(flat_triangles_meet(t, {0, 1, 2}, tri(1, 0, 0, 0, 0.5, -1), {1, 0, 3}));   // glued across
  EXPECT_TRUE(flat_triangles_meet(t, {0, 1, 2}, tri(1, 0, 0, 0, 0.5, 1e-9), {1, 0, 3}));  // folded over
  EXPECT_TRUE(flat_triangles_meet(t, {0, 1, 2}, tri(1, 0, 0, 0, 0.5, 0), {1, 0, 3}));     // on the edge
  EXPECT_TRUE(flat_triangles_meet(t, {0, 1, 2}, tri(0, 0, 1, 0, 0, 1), {0, 1, 2}));       // the same face
}

TEST(FlatTrianglesMeet, ASharedCornerMeetsWhenTheSectorsOverlap) {
  const FlatTriangle t = tri(0, 0, 1, 0, 0, 1);  // sector 0..90 degrees at corner 0
  // The next sector, from 1e-9 rad past 90 degrees on: apart.
  EXPECT_FALSE(flat_triangles_meet(t, {0, 1, 2}, tri(0, 0, -2e-9, 2, -1, 1), {0, 3, 4}));
  // Along t's ray: u's edge runs over t's, which counts as meeting (the outlines would touch).
  EXPECT_TRUE(flat_triangles_meet(t, {0, 1, 2}, tri(0, 0, 0, 2, -1, 1), {0, 3, 4}));
  // Turned 1e-9 rad into t: its corner is inside t.
  EXPECT_TRUE(flat_triangles_meet(t, {0, 1, 2}, tri(0, 0, 1e-9, 0.5, -1, 1), {0, 3, 4}));
  // The same sector, a smaller triangle: no edge crosses, no corner is outside the other.
  EXPECT_TRUE(flat_triangles_meet(t, {0, 1, 2}, tri(0, 0, 0.5, 0, 0, 0.5), {0, 3, 4}));
  // The opposite quadrant: apart.
  EXPECT_FALSE(flat_triangles_meet(t, {0, 1, 2}, tri(0, 0, -1, 0, 0, -1), {0, 3, 4}));
  // Apart at the corner but crossing further out: an edge of u cuts t's far side.
  EXPECT_TRUE(flat_triangles_meet(t, {0, 1, 2}, tri(0, 0, 1, -1, 0.2, 0.9), {0, 3, 4}));
  // Sectors 1e-9 rad into each other with both of u's other corners outside t: its edge from the
  // shared corner crosses t's far side.
  EXPECT_TRUE(flat_triangles_meet(t, {0, 1, 2}, tri(0, 0, 2e-9, 2, -1, 1), {0, 3, 4}));
}

}  // namespace
}  // namespace unfurl
