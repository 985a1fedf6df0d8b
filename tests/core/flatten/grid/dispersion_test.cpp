#include "core/flatten/grid/dispersion.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/flatten/grid/relax.h"
#include "core/flatten/grid/relax_fixtures.h"
#include "core/surface/cylinder.h"

namespace unfurl {
namespace {

using test::hemisphere;
using test::kWhole;
using test::whole_development;

// Dsp per point and per curve: their means are the piece's Dsp; the curves far from the initial one
// carry more of it on a sphere (the angle constraints conflict more as the piece grows); the
// cylinder's are zero; develop_relax records the per-curve values of the piece it returns.
TEST(RelaxDispersion, PerPointAndPerCurveAverageToThePiecesDispersion) {
  const SampledGrid g = hemisphere(17, 60);
  const GridPiece p = whole_development(g);
  const Eigen::VectorXd d = point_dispersion(g, p);
  ASSERT_EQ(d.size(), p.P.rows());
  EXPECT_NEAR(d.mean(), mean_dispersion(g, p), 1e-15);
  EXPECT_GE(d.minCoeff(), 0);
  const std::vector<double> c = curve_dispersion(g, p);
  ASSERT_EQ(c.size(), static_cast<size_t>(p.rect.ni()));
  double mean = 0;
  for (double v : c) mean += v / static_cast<double>(c.size());
  EXPECT_NEAR(mean, mean_dispersion(g, p), 1e-15);
  EXPECT_GT(c.front(), c[c.size() / 2]);
  EXPECT_GT(c.back(), c[c.size() / 2]);
  const SampledGrid cyl = sample_grid(*make_cylinder({}), 17, 9);
  for (double v : curve_dispersion(cyl, whole_development(cyl))) EXPECT_NEAR(v, 0, 1e-18);
  const GridPiece r = develop_relax(g, {InitialCurve::Family::U, 8}, QuadMask::all_free(g.nu, g.nv), kWhole);
  EXPECT_EQ(r.curve_dispersion, curve_dispersion(g, r));
}

}  // namespace
}  // namespace unfurl
