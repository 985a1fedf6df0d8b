#include "core/flatten/grid/piece_mesh.h"

#include <gtest/gtest.h>

#include "core/analysis/distortion.h"
#include "core/flatten/grid/piece_edge_error.h"
#include "core/flatten/grid/relax_fixtures.h"

namespace unfurl {
namespace {

using test::hemisphere;
using test::whole_development;

TEST(RelaxPieceMesh, EdgeErrorIsTheSummaryFigure) {
  const SampledGrid g = hemisphere(17, 90);
  const GridPiece p = whole_development(g);
  EXPECT_NEAR(piece_edge_error(g, p), summarize_distortion(piece_mesh(g, p)).edge_length_error.mean, 1e-14);
}

TEST(RelaxPieceMesh, HasTheTwoGridTrianglesPerQuadLessCollapsedOnes) {
  const SampledGrid g = hemisphere(9);
  const GridPiece p = whole_development(g);
  const TriMesh m = piece_mesh(g, p);
  EXPECT_EQ(m.num_faces(), grid_triangle_count(9, 9));
  EXPECT_EQ(m.num_vertices(), 81);
  EXPECT_TRUE(m.has_uv());
  // {M_i-1j-1, M_ij-1, M_i-1j} first.
  EXPECT_EQ(m.F(0, 0), p.local(0, 0));
  EXPECT_EQ(m.F(0, 1), p.local(1, 0));
  EXPECT_EQ(m.F(0, 2), p.local(0, 1));
  const SampledGrid pole = hemisphere(9, 90);
  const TriMesh mp = piece_mesh(pole, whole_development(pole));
  EXPECT_EQ(mp.num_faces(), grid_triangle_count(9, 9) - 2 * 8);  // one triangle per quad at each pole
}

}  // namespace
}  // namespace unfurl
