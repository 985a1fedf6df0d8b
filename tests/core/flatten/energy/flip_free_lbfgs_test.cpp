// The flip-free L-BFGS (flip_free_lbfgs.h): it finds the minimum of a convex energy whose minimum
// has no fold, and keeps every triangle positive when the energy's own minimum is the mirror image
// (where an unbounded line search would flip every triangle); a folded start and bad options are
// refused.
#include "core/flatten/energy/flip_free_lbfgs.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/flatten/energy/length_area_energy.h"
#include "support/small_meshes.h"

namespace unfurl {
namespace {

// E = sum |U - T|^2, minimum U = T.
EnergyWithGradient pull_to(const MatrixX2d& T) {
  return [T](const MatrixX2d& U, MatrixX2d& G) {
    G = 2 * (U - T);
    return (U - T).squaredNorm();
  };
}

MatrixX2d xy(const TriMesh& m) { return m.V.leftCols<2>(); }

TEST(FlipFreeLbfgs, FindsTheMinimumOfAConvexEnergyWithoutFolds) {
  const TriMesh m = test::grid_disc(6);
  MatrixX2d T = xy(m);
  T.col(0) *= 2.0;                                                             // a stretch: no fold
  const MatrixX2d U0 = xy(m) + MatrixX2d::Constant(m.num_vertices(), 2, 0.3);  // moved, no fold
  const FlipFreeMinimiserResult r = minimise_flip_free(pull_to(T), m.F, U0, {.tolerance = 0, .energy_floor = 1e-24});
  EXPECT_EQ(r.stop, FlipFreeMinimiserResult::Stop::Floor);
  EXPECT_LT((r.U - T).cwiseAbs().maxCoeff(), 1e-11);
  EXPECT_LT(r.iterations, 20);  // a quadratic with identity Hessian: L-BFGS needs a few steps
  for (size_t k = 1; k < r.energy.size(); ++k) EXPECT_LT(r.energy[k], r.energy[k - 1]);
}

TEST(FlipFreeLbfgs, NeverCrossesAFoldEvenWhenTheMinimumIsTheMirrorImage) {
  const TriMesh m = test::grid_disc(5);
  MatrixX2d T = xy(m);
  T.col(1) *= -1;  // every triangle flipped at the minimum
  const FlipFreeMinimiserResult r = minimise_flip_free(pull_to(T), m.F, xy(m), {.max_iterations = 200});
  EXPECT_TRUE((signed_double_areas(m.F, r.U).array() > 0).all());
  EXPECT_LT(r.energy.back(), 0.8 * r.energy.front());  // it moved towards T as far as a fold allows
  EXPECT_GT(r.capped_steps, 0);                        // and the bound is what stopped it going further
}

TEST(FlipFreeLbfgs, RefusesAFoldedStartAndBadOptions) {
  const TriMesh m = test::grid_disc(2);
  MatrixX2d folded = xy(m);
  folded.col(0) *= -1;
  EXPECT_THROW(minimise_flip_free(pull_to(xy(m)), m.F, folded), InvalidInput);
  EXPECT_THROW(minimise_flip_free(pull_to(xy(m)), m.F, xy(m), {.max_iterations = -1}), InvalidInput);
  EXPECT_THROW(minimise_flip_free(pull_to(xy(m)), m.F, xy(m), {.tolerance = -1}), InvalidInput);
  EXPECT_THROW(minimise_flip_free(pull_to(xy(m)), m.F, xy(m), {.memory = 0}), InvalidInput);
  EXPECT_THROW(minimise_flip_free(pull_to(xy(m)), m.F, xy(m), {.step_fraction = 1}), InvalidInput);
}

}  // namespace
}  // namespace unfurl
