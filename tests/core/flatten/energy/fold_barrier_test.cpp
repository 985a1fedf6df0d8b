// The fold barrier (fold_barrier.h): each shape's per-triangle derivatives are those of its value
// (central differences), the smooth shape vanishes to second order at its threshold where the
// log-squared one keeps a curvature jump, both are zero above the threshold and infinite at a fold,
// and the gradient of B over a mesh is the central difference of B.
#include "core/flatten/energy/fold_barrier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/flatten/energy/length_area_energy.h"
#include "support/small_meshes.h"

namespace unfurl {
namespace {

constexpr FoldBarrier::Shape kShapes[] = {FoldBarrier::Shape::Smooth, FoldBarrier::Shape::LogSquared};

TEST(FoldBarrier, TermDerivativesAreTheCentralDifferencesOfItsValue) {
  const double area2 = 3.0, x0 = 0.1;
  for (const FoldBarrier::Shape shape : kShapes)
    for (const double x : {0.001, 0.01, 0.03, 0.07, 0.099}) {
      const double D = x * area2, h = 1e-6 * D;
      const FoldBarrier::Term t = FoldBarrier::term(D, area2, x0, shape);
      const FoldBarrier::Term p = FoldBarrier::term(D + h, area2, x0, shape),
                              m = FoldBarrier::term(D - h, area2, x0, shape);
      EXPECT_GT(t.value, 0) << x;
      EXPECT_NEAR(t.d1, (p.value - m.value) / (2 * h), 1e-6 * std::abs(t.d1)) << x;
      EXPECT_NEAR(t.d2, (p.d1 - m.d1) / (2 * h), 1e-6 * std::abs(t.d2)) << x;
      EXPECT_LT(t.d1, 0) << x;  // the barrier pushes the area up
      EXPECT_GT(t.d2, 0) << x;  // and is convex in it
    }
}

TEST(FoldBarrier, SmoothShapeVanishesToSecondOrderAtItsThresholdWhereLogSquaredJumpsInCurvature) {
  const double area2 = 2.0, x0 = 0.1, below = x0 * area2 * (1 - 1e-7);
  const FoldBarrier::Term s = FoldBarrier::term(below, area2, x0, FoldBarrier::Shape::Smooth);
  const FoldBarrier::Term l = FoldBarrier::term(below, area2, x0, FoldBarrier::Shape::LogSquared);
  const FoldBarrier::Term s_mid = FoldBarrier::term(0.5 * x0 * area2, area2, x0, FoldBarrier::Shape::Smooth);
  EXPECT_LT(std::abs(s.d2), 1e-5 * s_mid.d2);  // curvature continuous: it tends to 0 at x0
  // log(y)^2 has curvature 2 / x0^2 in x at x0: (area2 / 2) (2 / x0^2) / area2^2 in D.
  EXPECT_NEAR(l.d2, 1 / (x0 * x0 * area2), 1e-5 / (x0 * x0 * area2));
  for (const FoldBarrier::Shape shape : kShapes) {
    const FoldBarrier::Term above = FoldBarrier::term(x0 * area2, area2, x0, shape);
    EXPECT_EQ(above.value, 0);
    EXPECT_EQ(above.d1, 0);
    EXPECT_EQ(above.d2, 0);
    // It grows without bound as the triangle collapses.
    EXPECT_GT(FoldBarrier::term(1e-12 * area2, area2, x0, shape).value,
              100 * FoldBarrier::term(0.5 * x0 * area2, area2, x0, shape).value);
  }
}

TEST(FoldBarrier, GradientIsTheCentralDifferenceOfTheBarrierAndAFoldIsInfinite) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  const TriMesh m = test::grid_disc(4);
  MatrixX2d U(m.num_vertices(), 2);
  for (int v = 0; v < m.num_vertices(); ++v) U.row(v) << m.V(v, 0) + jitter(rng) / 4, 0.5 * m.V(v, 1) + jitter(rng) / 4;
  const LengthAreaEnergy E(m, 0.5);
  ASSERT_TRUE((signed_double_areas(E.faces(), U).array() > 0).all());
  for (const FoldBarrier::Shape shape : kShapes) {
    const FoldBarrier B{E.faces(), E.face_area2(), 0.9, shape};  // x0 high enough to hold triangles
    ASSERT_GT(B.held(U), 0);
    MatrixX2d G = MatrixX2d::Zero(U.rows(), 2);
    const double b = B.value(U, &G);
    EXPECT_GT(b, 0);
    double scale = G.cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0);
    for (Eigen::Index k = 0; k < U.size(); ++k) {
      MatrixX2d Up = U, Um = U;
      const double h = 1e-6;
      Up(k / 2, k % 2) += h;
      Um(k / 2, k % 2) -= h;
      EXPECT_NEAR(G(k / 2, k % 2), (B.value(Up) - B.value(Um)) / (2 * h), 1e-6 * scale) << k;
    }
    MatrixX2d folded = U;
    folded.row(E.faces()(0, 0)) = folded.row(E.faces()(0, 1));  // triangle 0 collapses
    EXPECT_EQ(B.value(folded), std::numeric_limits<double>::infinity());
  }
}

}  // namespace
}  // namespace unfurl
