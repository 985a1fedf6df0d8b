#include "core/flatten/grid/centroid_stencil.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/flatten/grid/angle_preserver.h"
#include "core/flatten/grid/geodesic.h"
#include "core/flatten/grid/relax_fixtures.h"

namespace unfurl {
namespace {

using test::hemisphere;
using test::kWhole;

TEST(RelaxStencil, CandidatesAreTheAnglePreserverPoints) {
  const SampledGrid g = hemisphere(17);
  const GridPiece piece = develop_geodesic(g, {InitialCurve::Family::U, 8}, QuadMask::all_free(17, 17), kWhole);
  const CentroidStencil s = centroid_stencil(g, piece.rect);
  ASSERT_EQ(s.start.size(), size_t(17 * 17 + 1));
  const int nj = piece.rect.nj();
  int checked = 0;
  for (int p : {0, 5, 17 * 8 + 8, 17 * 3 + 16, 17 * 16 + 16}) {
    const int i = p / nj, j = p % nj;
    for (int c = s.start[size_t(p)]; c < s.start[size_t(p) + 1]; ++c) {
      const auto& k = s.cand[size_t(c)];
      const int ea = k.edge / 2, eb = ea + (k.edge % 2 ? 1 : nj);
      ASSERT_TRUE(ea == k.kl || eb == k.kl);
      const int r = ea == k.kl ? eb : ea;
      const int ki = k.kl / nj, kj = k.kl % nj, ri = r / nj, rj = r % nj;
      // Neighbour is a grid neighbour; reference a neighbour of it other than M_ij.
      EXPECT_EQ(std::abs(ki - i) + std::abs(kj - j), 1);
      EXPECT_EQ(std::abs(ri - ki) + std::abs(rj - kj), 1);
      EXPECT_NE(r, p);
      const Eigen::Vector2d Pkl = piece.P.row(k.kl).transpose(), Pr = piece.P.row(r).transpose();
      const Eigen::Vector2d e = (piece.P.row(eb) - piece.P.row(ea)).transpose().normalized();
      const Eigen::Vector2d mine = Pkl + k.x1 * e + k.x2 * Eigen::Vector2d(-e.y(), e.x());
      const Eigen::Vector2d ref =
          angle_preserver(g.point(ri, rj), g.point(ki, kj), g.point(i, j), g.normal(ki, kj), Pr, Pkl);
      EXPECT_LT((mine - ref).norm(), 1e-12 * 100);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 4 + 7 + 12 + 7 + 4);
}

TEST(RelaxStencil, CountsTwelveCandidatesInsideAndFewerAtTheBorder) {
  const SampledGrid g = hemisphere(9);
  const CentroidStencil s = centroid_stencil(g, {0, 8, 0, 8});
  auto count = [&](int i, int j) { return s.start[size_t(i * 9 + j) + 1] - s.start[size_t(i * 9 + j)]; };
  EXPECT_EQ(count(4, 4), 12);  // all four neighbours, three angles each
  EXPECT_EQ(count(1, 4), 11);  // neighbour on the border has no reference beyond it
  EXPECT_EQ(count(0, 4), 7);   // border point: 3 + 2 + 2
  EXPECT_EQ(count(0, 0), 4);   // corner: 2 + 2
  EXPECT_EQ(count(1, 1), 10);
}

}  // namespace
}  // namespace unfurl
