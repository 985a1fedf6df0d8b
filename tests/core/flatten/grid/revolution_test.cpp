#include "core/flatten/grid/revolution.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/flatten/grid/pieces.h"
#include "core/surface/builtin_surfaces.h"

namespace unfurl {
namespace {

using Family = InitialCurve::Family;

const DevelopFn kRevolution = [](const SampledGrid& g, const InitialCurve& c, const QuadMask& m, const GrowOptions& o) {
  return develop_revolution(g, c, m, o);
};

TEST(Revolution, HemisphereAroundItsCentralMeridianIsSansonsProjection) {
  const double R = 50;
  for (int n : {17, 33}) {
    const SampledGrid g = sample_grid(*make_builtin_surface("hemisphere", {{"radius", R}}), n, n);
    const int i0 = n / 2;
    const GridPiece p = develop_revolution(g, {Family::U, i0, 0, -1}, QuadMask::all_free(n, n), {1e9, 1e9});
    ASSERT_EQ(p.rect.ni(), n);
    // Sanson: x = R lon cos(lat), y = R lat (here y from the south pole: R (lat + pi/2)).
    // Chords shorten arcs by a factor 1 - d^2/24 for an angular step d: the sampling error.
    const double d = std::numbers::pi / (n - 1);
    const double tol = R * std::numbers::pi * d * d / 24 * 1.01 + 1e-9;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double lon = g.u[i], lat = g.v[j];
        EXPECT_NEAR(p.p(i, j).x(), R * lon * std::cos(lat), tol) << i << "," << j;
        EXPECT_NEAR(p.p(i, j).y(), R * (lat + std::numbers::pi / 2), tol) << i << "," << j;
      }
  }
}

TEST(Revolution, MetricGrowsAwayFromTheInitialMeridianAndStopsTheGrowth) {
  const SampledGrid g = sample_grid(*make_builtin_surface("hemisphere"), 33, 33);
  const GridPiece all = develop_revolution(g, {Family::U, 16, 0, -1}, QuadMask::all_free(33, 33), {1e9, 1e9});
  for (int i = 17; i < 32; ++i) EXPECT_GT(all.curve_metric[i + 1], all.curve_metric[i]);
  const double T = all.curve_metric[24] * (1 + 1e-9);  // curves 8 and 24 agree up to rounding
  const GridPiece part = develop_revolution(g, {Family::U, 16, 0, -1}, QuadMask::all_free(33, 33), {T, T});
  EXPECT_EQ(part.rect.i1, 24);
  EXPECT_EQ(part.rect.i0, 8);  // symmetric hemisphere, symmetric piece
  for (double m : part.curve_metric) EXPECT_LE(m, T);
}

}  // namespace
}  // namespace unfurl
