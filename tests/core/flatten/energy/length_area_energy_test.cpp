// The length-area energy (length_area_energy.h, Azariadis and Sapidis 2005 eqs. 38-40): its terms
// match eqs. 39 and 40 summed literally over vertices and their neighbours, its gradient matches
// central finite differences on random meshes and flat points, it vanishes for an isometry and
// penalises a flipped triangle more than the same triangle unflipped.
#include "core/flatten/energy/length_area_energy.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "core/error.h"
#include "support/small_meshes.h"

namespace unfurl {
namespace {

// A grid disc lifted to a random bumpy surface, with random flat points near its (x, y).
struct RandomCase {
  TriMesh mesh;
  MatrixX2d U;
};

RandomCase random_case(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2), height(-0.5, 0.5);
  RandomCase c{test::grid_disc(n), {}};
  c.U.resize(c.mesh.num_vertices(), 2);
  for (int v = 0; v < c.mesh.num_vertices(); ++v) {
    c.mesh.V(v, 2) = height(rng) / n;
    c.U(v, 0) = 1.3 * c.mesh.V(v, 0) + jitter(rng) / n;
    c.U(v, 1) = 0.9 * c.mesh.V(v, 1) + jitter(rng) / n;
  }
  return c;
}

// Eqs. 39 and 40 as written: over every vertex i, its neighbours j, and the pairs (j, k) forming an
// (oriented) triangle with i.
double literal_length(const TriMesh& m, const MatrixX2d& U) {
  std::vector<std::set<int>> nb(static_cast<size_t>(m.num_vertices()));
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      nb[static_cast<size_t>(m.F(f, k))].insert(m.F(f, (k + 1) % 3));
      nb[static_cast<size_t>(m.F(f, (k + 1) % 3))].insert(m.F(f, k));
    }
  double e = 0;
  for (int i = 0; i < m.num_vertices(); ++i)
    for (int j : nb[static_cast<size_t>(i)]) {
      const double L2 = (m.V.row(i) - m.V.row(j)).squaredNorm(), l2 = (U.row(i) - U.row(j)).squaredNorm();
      e += (l2 - L2) * (l2 - L2) / L2;
    }
  return 2 * e;
}

double literal_area(const TriMesh& m, const MatrixX2d& U) {
  double e = 0;
  for (int f = 0; f < m.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) {  // vertex i = corner c, (j, k) the next corners in face order
      const int i = m.F(f, c), j = m.F(f, (c + 1) % 3), k = m.F(f, (c + 2) % 3);
      const Eigen::Vector2d a = U.row(j) - U.row(i), b = U.row(k) - U.row(i);
      const Eigen::Vector3d A = m.V.row(j) - m.V.row(i), B = m.V.row(k) - m.V.row(i);
      const double det = a.x() * b.y() - a.y() * b.x(), cross = A.cross(B).norm();
      e += (det - cross) * (det - cross) / cross;
    }
  return e;
}

TEST(LengthAreaEnergy, TermsAreEquations39And40SummedOverVertices) {
  const RandomCase c = random_case(4, 7);
  const LengthAreaEnergy E(c.mesh, 0.3);
  const double lit_l = literal_length(c.mesh, c.U), lit_a = literal_area(c.mesh, c.U);
  EXPECT_GT(lit_l, 0);
  EXPECT_GT(lit_a, 0);
  EXPECT_NEAR(E.length_term(c.U), lit_l, 1e-12 * lit_l);
  EXPECT_NEAR(E.area_term(c.U), lit_a, 1e-12 * lit_a);
  EXPECT_NEAR(E.value(c.U), 0.3 * lit_l + 0.7 * lit_a, 1e-12 * (lit_l + lit_a));
}

TEST(LengthAreaEnergy, GradientMatchesCentralDifferences) {
  for (unsigned seed : {1u, 2u, 3u}) {
    for (double alpha : {0.0, 0.2, 0.5, 1.0}) {
      const RandomCase c = random_case(5, seed);
      const LengthAreaEnergy E(c.mesh, alpha);
      MatrixX2d G;
      const double e0 = E.value_and_gradient(c.U, G);
      EXPECT_NEAR(e0, E.value(c.U), 1e-14 * e0);
      const double h = 1e-6;
      double worst = 0, scale = G.cwiseAbs().maxCoeff();
      ASSERT_GT(scale, 0);
      for (int v = 0; v < c.mesh.num_vertices(); ++v)
        for (int d = 0; d < 2; ++d) {
          MatrixX2d Up = c.U, Um = c.U;
          Up(v, d) += h;
          Um(v, d) -= h;
          const double fd = (E.value(Up) - E.value(Um)) / (2 * h);
          worst = std::max(worst, std::abs(fd - G(v, d)));
        }
      EXPECT_LT(worst, 1e-6 * scale) << "seed " << seed << " alpha " << alpha;
    }
  }
}

TEST(LengthAreaEnergy, VanishesForAnIsometryAndPenalisesAFlip) {
  // A planar mesh: its own (x, y) rotated and moved is an isometry, E = 0.
  const TriMesh m = test::grid_disc(3);
  const LengthAreaEnergy E(m, 0.5);
  MatrixX2d U(m.num_vertices(), 2);
  const Eigen::Rotation2Dd R(0.7);
  for (int v = 0; v < m.num_vertices(); ++v)
    U.row(v) = (R * Eigen::Vector2d(m.V(v, 0), m.V(v, 1)) + Eigen::Vector2d(3, -2)).transpose();
  EXPECT_LT(E.value(U), 1e-24);
  // The mirror image keeps every length (E_length = 0) and flips every triangle: E_area is then
  // 3 sum (-2A - 2A)^2 / 2A = 24 * surface area.
  MatrixX2d M = U;
  M.col(1) *= -1;
  EXPECT_LT(E.length_term(M), 1e-20);
  EXPECT_NEAR(E.area_term(M), 24 * E.surface_area(), 1e-10);
  EXPECT_NEAR(E.surface_area(), 1.0, 1e-12);
  EXPECT_TRUE((signed_double_areas(E.faces(), U).array() > 0).all());
  EXPECT_TRUE((signed_double_areas(E.faces(), M).array() < 0).all());
}

TEST(LengthAreaEnergy, LeavesOutZeroAreaTrianglesAndRefusesAlphaOutsideUnitInterval) {
  // A sliver of zero area (a corner on the midpoint of an edge) is not in E: no division by zero.
  TriMesh m = test::grid_disc(2);
  const int nv = m.num_vertices();
  m.V.conservativeResize(nv + 1, 3);
  m.V.row(nv) = 0.5 * (m.V.row(0) + m.V.row(1));
  m.F.conservativeResize(m.num_faces() + 1, 3);
  m.F.row(m.num_faces() - 1) << 0, 1, nv;
  const LengthAreaEnergy E(m, 0.5);
  EXPECT_EQ(E.faces().rows(), m.num_faces() - 1);
  MatrixX2d U = m.V.leftCols<2>();
  U(nv, 1) += 0.1;  // the sliver opened in the plane: still not a term
  EXPECT_LT(E.value(U), 1e-24);
  EXPECT_THROW(LengthAreaEnergy(m, -0.1), InvalidInput);
  EXPECT_THROW(LengthAreaEnergy(m, 1.1), InvalidInput);
  EXPECT_THROW(LengthAreaEnergy(m, NAN), InvalidInput);
}

}  // namespace
}  // namespace unfurl
