// The flip-free damped Newton minimiser (flip_free_newton.h): a quadratic with its exact Hessian is
// minimised in one step (then rounding); it keeps every triangle positive when the energy's own
// minimum is the mirror image; a folded start and bad options are refused.
#include "core/flatten/energy/flip_free_newton.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/flatten/energy/length_area_energy.h"
#include "support/small_meshes.h"

namespace unfurl {
namespace {

// E = sum |U - T|^2, gradient 2 (U - T), Hessian 2 I; minimum U = T.
EnergyWithHessian pull_to(const MatrixX2d& T) {
  return [T](const MatrixX2d& U, MatrixX2d* G, Eigen::SparseMatrix<double>* H) {
    if (G) *G = 2 * (U - T);
    if (H) {
      H->resize(U.size(), U.size());
      H->setIdentity();
      *H *= 2.0;
    }
    return (U - T).squaredNorm();
  };
}

MatrixX2d xy(const TriMesh& m) { return m.V.leftCols<2>(); }

TEST(FlipFreeNewton, MinimisesAQuadraticInOneStepUpToTheDamping) {
  const TriMesh m = test::grid_disc(6);
  MatrixX2d T = xy(m);
  T.col(0) *= 2.0;                                                             // a stretch: no fold on the way
  const MatrixX2d U0 = xy(m) + MatrixX2d::Constant(m.num_vertices(), 2, 0.3);  // moved, no fold
  const FlipFreeMinimiserResult r =
      minimise_flip_free_newton(pull_to(T), m.F, U0, {.tolerance = 0, .energy_floor = 1e-24});
  EXPECT_EQ(r.stop, FlipFreeMinimiserResult::Stop::Floor);
  EXPECT_TRUE(r.converged());
  EXPECT_LT((r.U - T).cwiseAbs().maxCoeff(), 1e-12);
  // The first step leaves lambda / (1 + lambda) = 1e-8 of the error, E 1e-16 of the start's.
  ASSERT_GE(r.energy.size(), 2u);
  EXPECT_LT(r.energy[1], 1e-15 * r.energy[0]);
  EXPECT_LE(r.iterations, 3);
  EXPECT_EQ(r.capped_steps, 0);
}

TEST(FlipFreeNewton, NeverCrossesAFoldEvenWhenTheMinimumIsTheMirrorImage) {
  const TriMesh m = test::grid_disc(5);
  MatrixX2d T = xy(m);
  T.col(1) *= -1;  // every triangle flipped at the minimum
  const FlipFreeMinimiserResult r = minimise_flip_free_newton(pull_to(T), m.F, xy(m), {.max_iterations = 100});
  EXPECT_TRUE((signed_double_areas(m.F, r.U).array() > 0).all());
  EXPECT_LT(r.energy.back(), 0.8 * r.energy.front());  // it moved towards T as far as a fold allows
  EXPECT_GT(r.capped_steps, 0);                        // and the bound is what stopped it going further
  for (size_t k = 1; k < r.energy.size(); ++k) EXPECT_LT(r.energy[k], r.energy[k - 1]);
}

TEST(FlipFreeNewton, RefusesAFoldedStartAndBadOptions) {
  const TriMesh m = test::grid_disc(2);
  MatrixX2d folded = xy(m);
  folded.col(0) *= -1;
  EXPECT_THROW(minimise_flip_free_newton(pull_to(xy(m)), m.F, folded), InvalidInput);
  EXPECT_THROW(minimise_flip_free_newton(pull_to(xy(m)), m.F, xy(m), {.max_iterations = -1}), InvalidInput);
  EXPECT_THROW(minimise_flip_free_newton(pull_to(xy(m)), m.F, xy(m), {.tolerance = -1}), InvalidInput);
  EXPECT_THROW(minimise_flip_free_newton(pull_to(xy(m)), m.F, xy(m), {.step_fraction = 1}), InvalidInput);
  EXPECT_THROW(minimise_flip_free_newton(pull_to(xy(m)), m.F, xy(m), {.lambda = 0}), InvalidInput);
}

}  // namespace
}  // namespace unfurl
