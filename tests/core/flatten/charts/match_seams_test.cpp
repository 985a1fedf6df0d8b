#include "core/flatten/charts/match_seams.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/registry.h"

namespace unfurl {
namespace {

// A cylinder of radius 30 and height 50 on a 25 x 6 grid of its chord mesh (24 steps around), cut
// along u = 0 and u = pi into two halves, each developed exactly: x = the chords' cumulative length,
// y = height. Every triangle is isometric and every seam side has its 3D length (the seams already match).
// `stretch` scales the second half's y (along the seams): its seams are then too long by that factor.
Flattening cylinder_halves(double stretch = 1.0) {
  const int nu = 24, nv = 6;
  const double R = 30, H = 50, du = 2 * M_PI / nu, chord = 2 * R * std::sin(du / 2);
  MatrixX3d V(nu * nv, 3);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) V.row(i * nv + j) << R * std::cos(i * du), R * std::sin(i * du), H * j / (nv - 1);
  std::vector<Chart> charts(2);
  for (int h = 0; h < 2; ++h) {
    Chart& c = charts[static_cast<size_t>(h)];
    const int w = nu / 2 + 1;  // columns i = 12 h .. 12 h + 12 (the second ends on u = 2 pi = column 0)
    c.mesh.V.resize(w * nv, 3);
    c.mesh.UV.resize(w * nv, 2);
    for (int i = 0; i < w; ++i)
      for (int j = 0; j < nv; ++j) {
        const int l = i * nv + j, g = ((h * nu / 2 + i) % nu) * nv + j;
        c.mesh.V.row(l) = V.row(g);
        c.source_vertex.push_back(g);
        c.mesh.UV.row(l) << i * chord, (h == 1 ? stretch : 1.0) * H * j / (nv - 1);
      }
    c.mesh.F.resize(2 * (w - 1) * (nv - 1), 3);
    int f = 0;
    for (int i = 0; i + 1 < w; ++i)
      for (int j = 0; j + 1 < nv; ++j) {
        const int a = i * nv + j, b = (i + 1) * nv + j;
        c.mesh.F.row(f++) << a, b, b + 1;
        c.mesh.F.row(f++) << a, b + 1, a + 1;
      }
    c.mesh.FUV = c.mesh.F;
    c.figures.method = "test";
  }
  return assemble_flattening("test", V, std::move(charts), true);
}

TEST(MatchSeams, LeavesAnExactDevelopmentWithMatchingSeamsAsItIs) {
  const Flattening f = cylinder_halves();
  const Flattening m = match_seams(f);
  ASSERT_TRUE(m.seam_match.has_value());
  EXPECT_EQ(m.seam_match->before.seam_sides, 2 * 2 * 5);  // two seams of 5 sides, each seen from both halves
  EXPECT_LT(m.seam_match->before.max_side_error_mm, 1e-12);
  EXPECT_TRUE(m.seam_match->kept.empty());
  ASSERT_EQ(m.charts.size(), 2u);
  for (size_t k = 0; k < 2; ++k)
    EXPECT_LT((m.charts[k].mesh.UV - f.charts[k].mesh.UV).cwiseAbs().maxCoeff(), 1e-9) << "chart " << k;
  EXPECT_NEAR(m.seam_match->after.isometric.max, 1.0, 1e-9);
}

TEST(MatchSeams, BringsStretchedSeamsBackToTheirSurfaceLength) {
  const Flattening f = cylinder_halves(1.05);  // the second half's seams 5% (2.5 mm) too long
  EXPECT_NEAR(match_seams(cylinder_halves()).seam_match->before.max_side_error_rel, 0.0, 1e-12);
  const Flattening m = match_seams(f);
  const SeamMatchReport& r = *m.seam_match;
  EXPECT_NEAR(r.before.max_side_error_rel, 0.05, 1e-9);
  EXPECT_LT(r.after.max_side_error_mm, 1e-3);
  // The halves are developable: matched, the second half is its exact development again (up to a
  // rigid motion), so every measure returns to 1.
  EXPECT_NEAR(r.after.isometric.max, 1.0, 1e-4);
  EXPECT_NEAR(r.after.area.max, 1.0, 1e-4);
  EXPECT_GT(r.before.area.max, 1.04);
  for (const Problem& p : check_flattening(m)) ADD_FAILURE() << p.text();
}

TEST(MatchSeams, IsAnOptionOfEveryMethodButCatmullAndRefusesParameterCoordinates) {
  for (const MethodInfo& m : flatten_methods())
    EXPECT_EQ(m.option("match-seams") != nullptr, m.name != "catmull") << m.name;
  Flattening f = cylinder_halves();
  f.uv_scale_is_physical = false;
  EXPECT_THROW(match_seams(f), InvalidInput);
}

}  // namespace
}  // namespace unfurl
