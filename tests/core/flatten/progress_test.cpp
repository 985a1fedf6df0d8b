#include "core/flatten/progress.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/flatten/grid/pieces.h"
#include "core/flatten/grid/relax.h"
#include "core/flatten/mesh/arap.h"
#include "core/flatten/mesh/open_grid.h"
#include "core/flatten/registry.h"
#include "core/surface/builtin_surfaces.h"

namespace unfurl {
namespace {

using Family = InitialCurve::Family;

SampledGrid sphere_grid() { return sample_grid(*make_builtin_surface("sphere"), 33, 17); }

TEST(Progress, ReachesOneWhenTheAutomaticCoverFinishes) {
  const SampledGrid g = sphere_grid();
  Progress progress;
  PiecesOptions o;
  o.progress = &progress;
  const std::vector<GridPiece> pieces = flatten_pieces(g, develop_function("geodesic"), o);
  EXPECT_GE(pieces.size(), 2u);
  EXPECT_EQ(progress.fraction.load(), 1.0);
}

TEST(Progress, RaisedCancelStopsBeforeTheFirstPiece) {
  const SampledGrid g = sphere_grid();
  Progress progress;
  progress.cancel = true;
  PiecesOptions o;
  o.progress = &progress;
  int calls = 0;
  const DevelopFn develop = develop_function("geodesic");
  const DevelopFn counting = [&](const SampledGrid& gg, const InitialCurve& c, const QuadMask& m,
                                 const GrowOptions& go) {
    ++calls;
    return develop(gg, c, m, go);
  };
  EXPECT_THROW(flatten_pieces(g, counting, o, develop), Cancelled);
  EXPECT_EQ(calls, 0);
}

TEST(Progress, CancelRaisedDuringThePieceStopsBeforeTheNextOneWithFractionBetweenZeroAndOne) {
  const SampledGrid g = sphere_grid();
  Progress progress;
  PiecesOptions o;
  o.progress = &progress;
  int calls = 0;
  const DevelopFn develop = develop_function("geodesic");
  const DevelopFn cancelling = [&](const SampledGrid& gg, const InitialCurve& c, const QuadMask& m,
                                   const GrowOptions& go) {
    ++calls;
    progress.cancel = true;  // as the UI thread would, while this piece grows
    return develop(gg, c, m, go);
  };
  EXPECT_THROW(flatten_pieces(g, cancelling, o, develop), Cancelled);
  EXPECT_EQ(calls, 1);
  EXPECT_GT(progress.fraction.load(), 0.0);
  EXPECT_LT(progress.fraction.load(), 1.0);
}

TEST(Progress, RelaxationChecksCancelBetweenIterations) {
  const SampledGrid g = sphere_grid();
  const GridPiece piece = develop_centroid(g, InitialCurve{Family::U, 16, 0, -1}, QuadMask::all_free(g.nu, g.nv), {});
  Progress progress;
  RelaxOptions o;
  o.relaxation = RelaxOptions::Relaxation::Centroid;
  o.progress = &progress;
  o.max_iterations = 3;
  o.variation_threshold = 0;
  EXPECT_NO_THROW(relax_piece(g, piece, o));
  progress.cancel = true;
  EXPECT_THROW(relax_piece(g, piece, o), Cancelled);
  o.relaxation = RelaxOptions::Relaxation::Energy;  // the energy relaxation checks it too
  EXPECT_THROW(relax_piece(g, piece, o), Cancelled);
  progress.cancel = false;
  EXPECT_NO_THROW(relax_piece(g, piece, o));
}

TEST(PiecesCurveGrow, EachExplicitCurveGrowsToItsOwnThresholds) {
  const SampledGrid g = sphere_grid();
  PiecesOptions o;
  o.auto_cover = false;
  o.curves = {InitialCurve{Family::U, 8, 0, -1}, InitialCurve{Family::U, 24, 0, -1}};
  o.curve_grow = {GrowOptions{0.0, 0.0}, GrowOptions{0.2, 0.2}};
  const std::vector<GridPiece> p = flatten_pieces(g, develop_function("geodesic"), o);
  ASSERT_EQ(p.size(), 2u);
  PiecesOptions wide = o;
  wide.curve_grow.clear();
  wide.grow = GrowOptions{0.2, 0.2};
  wide.curves = {o.curves[1]};
  const std::vector<GridPiece> w = flatten_pieces(g, develop_function("geodesic"), wide);
  // The zero threshold keeps the one minimum strip; the second piece matches a lone run at 0.2.
  EXPECT_LE(p[0].rect.ni(), 2);
  EXPECT_GT(p[1].rect.ni(), p[0].rect.ni());
  EXPECT_EQ(p[1].rect.i0, w[0].rect.i0);
  EXPECT_EQ(p[1].rect.i1, w[0].rect.i1);
  o.curve_grow.pop_back();
  EXPECT_THROW(flatten_pieces(g, develop_function("geodesic"), o), InvalidInput);
}

// ARAP reports its iterations (the viewer's bar and the command line's once stayed at 0 during arap).
TEST(Progress, ArapAdvancesWithItsIterationsAndHonoursCancel) {
  const SampledGrid g = sample_grid(*make_builtin_surface("hemisphere"), 17, 17);
  Progress progress;
  ArapOptions o;
  o.max_iterations = 4;
  o.energy_tolerance = 0;
  o.progress = &progress;
  const ArapResult r = arap_solve(open_grid_mesh(g), o);
  EXPECT_EQ(r.iterations, 4);
  EXPECT_DOUBLE_EQ(progress.fraction.load(), 1.0);
  progress.cancel = true;
  EXPECT_THROW(arap_solve(open_grid_mesh(g), o), Cancelled);
}

}  // namespace
}  // namespace unfurl
