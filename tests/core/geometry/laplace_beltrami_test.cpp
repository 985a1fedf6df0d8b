#include "core/geometry/laplace_beltrami.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <utility>

#include "core/error.h"
#include "core/geometry/mesh_curvature.h"
#include "core/geometry/sampled_mesh.h"
#include "core/mesh/topology.h"
#include "core/surface/builtin_surfaces.h"
#include "support/small_meshes.h"

namespace unfurl {
namespace {

using Sparse = Eigen::SparseMatrix<double>;
constexpr LaplaceWeights kAll[] = {LaplaceWeights::combinatorial, LaplaceWeights::uniform, LaplaceWeights::mean_value,
                                   LaplaceWeights::cotangent, LaplaceWeights::belkin};

// grid_disc(n) with inner vertices moved by up to 30 % of the step (seeded): planar, irregular.
TriMesh irregular_planar(int n) {
  TriMesh m = test::grid_disc(n);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-0.3 / n, 0.3 / n);
  for (int i = 0; i < m.num_vertices(); ++i) {
    const double x = m.V(i, 0), y = m.V(i, 1);
    if (x > 0 && x < 1 && y > 0 && y < 1) {
      m.V(i, 0) += U(rng);
      m.V(i, 1) += U(rng);
    }
  }
  return m;
}

std::vector<int> interior_vertices(const TriMesh& m) {
  const std::vector<std::vector<int>> loops = boundary_loops(m);
  std::vector<bool> b(static_cast<size_t>(m.num_vertices()), false);
  for (const auto& l : loops)
    for (int v : l) b[static_cast<size_t>(v)] = true;
  std::vector<int> out;
  for (int i = 0; i < m.num_vertices(); ++i)
    if (!b[static_cast<size_t>(i)]) out.push_back(i);
  return out;
}

// Largest |w_ij - w_ji| over the off-diagonal entries.
double asymmetry(const Sparse& L) {
  const Sparse D = L - Sparse(L.transpose());
  double m = 0;
  for (int k = 0; k < D.outerSize(); ++k)
    for (Sparse::InnerIterator it(D, k); it; ++it) m = std::max(m, std::abs(it.value()));
  return m;
}

// Off-diagonal entries that are not mesh edges, and the smallest off-diagonal weight.
std::pair<int, double> non_edges_and_min_weight(const TriMesh& mesh, const Sparse& L) {
  const EdgeTopology topo = edge_topology(mesh);
  std::set<std::pair<int, int>> edges;
  for (int e = 0; e < topo.num_edges(); ++e) edges.insert({topo.E(e, 0), topo.E(e, 1)});
  int non_edges = 0;
  double min_w = INFINITY;
  for (int k = 0; k < L.outerSize(); ++k)
    for (Sparse::InnerIterator it(L, k); it; ++it) {
      const int i = static_cast<int>(it.row()), j = static_cast<int>(it.col());
      if (i == j || it.value() == 0) continue;
      if (!edges.count({std::min(i, j), std::max(i, j)})) ++non_edges;
      min_w = std::min(min_w, it.value());
    }
  return {non_edges, min_w};
}

// Largest |(L phi)_i| over interior vertices for phi = 2x - 3y + 1 (Lin).
double linear_residual(const TriMesh& m, const Sparse& L) {
  const Eigen::VectorXd phi = 2 * m.V.col(0) - 3 * m.V.col(1) + Eigen::VectorXd::Ones(m.num_vertices());
  const Eigen::VectorXd r = L * phi;
  double worst = 0;
  for (int i : interior_vertices(m)) worst = std::max(worst, std::abs(r[i]));
  return worst;
}

TEST(LaplaceBeltrami, RowsSumToZeroForEveryWeighting) {
  const TriMesh m = irregular_planar(6);
  for (LaplaceWeights w : kAll) {
    const Sparse L = laplace_beltrami(m, w);
    EXPECT_LT((L * Eigen::VectorXd::Ones(m.num_vertices())).cwiseAbs().maxCoeff(), 1e-9) << to_string(w);
    EXPECT_EQ(L.rows(), m.num_vertices());
  }
}

TEST(LaplaceBeltrami, CombinatorialKeepsSymLocPosAndViolatesLin) {
  const TriMesh m = irregular_planar(6);
  const Sparse L = laplace_beltrami(m, LaplaceWeights::combinatorial);
  EXPECT_EQ(asymmetry(L), 0);
  const auto [non_edges, min_w] = non_edges_and_min_weight(m, L);
  EXPECT_EQ(non_edges, 0);
  EXPECT_EQ(min_w, 1);
  EXPECT_GT(linear_residual(m, L), 0.05);  // (Lin) fails on the irregular planar mesh ...
  EXPECT_LT(linear_residual(test::grid_disc(6), laplace_beltrami(test::grid_disc(6), LaplaceWeights::combinatorial)),
            1e-12);  // ... though it holds on the regular grid, whose stars are point-symmetric
}

TEST(LaplaceBeltrami, UniformKeepsLocPosAndViolatesLinAndSymAcrossValences) {
  const TriMesh m = irregular_planar(6);
  const Sparse L = laplace_beltrami(m, LaplaceWeights::uniform);
  const auto [non_edges, min_w] = non_edges_and_min_weight(m, L);
  EXPECT_EQ(non_edges, 0);
  EXPECT_GT(min_w, 0);
  EXPECT_GT(linear_residual(m, L), 0.01);
  // 1/N(i) != 1/N(j) between a corner (valence 2 or 3) and its neighbours: not in the seed's text,
  // but true of the weights as defined.
  EXPECT_GT(asymmetry(L), 0.1);
  for (int k = 0; k < L.outerSize(); ++k)
    for (Sparse::InnerIterator it(L, k); it; ++it)
      if (it.row() == it.col()) {
        EXPECT_DOUBLE_EQ(it.value(), -1);  // the weights of a row sum to 1
      }
}

TEST(LaplaceBeltrami, MeanValueKeepsLocPosLinAndViolatesSym) {
  const TriMesh m = irregular_planar(6);
  const Sparse L = laplace_beltrami(m, LaplaceWeights::mean_value);
  EXPECT_GT(asymmetry(L), 0.1);
  const auto [non_edges, min_w] = non_edges_and_min_weight(m, L);
  EXPECT_EQ(non_edges, 0);
  EXPECT_GT(min_w, 0);                      // tan(theta/2) > 0 for every angle in (0, pi)
  EXPECT_LT(linear_residual(m, L), 1e-10);  // mean value coordinates reproduce linear functions
}

TEST(LaplaceBeltrami, CotangentKeepsSymLocLinAndViolatesPosAtObtuseAngles) {
  const TriMesh m = irregular_planar(6);
  const Sparse L = laplace_beltrami(m, LaplaceWeights::cotangent);
  EXPECT_LT(asymmetry(L), 1e-12);
  EXPECT_EQ(non_edges_and_min_weight(m, L).first, 0);
  EXPECT_LT(linear_residual(m, L), 1e-10);
  // Two thin triangles on edge 0-1 whose opposite angles are about 157 degrees each:
  // cot = (a . b) / |a x b| = -0.96 / 0.4 = -2.4 for each, so w_01 = -4.8 < 0.
  TriMesh obtuse;
  obtuse.V.resize(4, 3);
  obtuse.V << 0, 0, 0, 2, 0, 0, 1, 0.2, 0, 1, -0.2, 0;
  obtuse.F.resize(2, 3);
  obtuse.F << 0, 1, 2, 1, 0, 3;
  const Sparse Lo = laplace_beltrami(obtuse, LaplaceWeights::cotangent);
  EXPECT_NEAR(Lo.coeff(0, 1), -4.8, 1e-12);
  EXPECT_LT(non_edges_and_min_weight(obtuse, Lo).second, 0);
  // On the right-triangle grid no weight is negative (diagonals get cot 90 = 0).
  EXPECT_GE(
      non_edges_and_min_weight(test::grid_disc(4), laplace_beltrami(test::grid_disc(4), LaplaceWeights::cotangent))
          .second,
      -1e-12);
}

TEST(LaplaceBeltrami, CotangentGivesTheMeanCurvatureNormal) {
  // (L x)_i / (2 A_i) = 2 H n: row by row the same H as mesh_curvature.
  const test::SampledMesh s = test::sample_mesh(make_builtin_surface("torus"), 25, 13);
  const Sparse L = laplace_beltrami(s.mesh, LaplaceWeights::cotangent);
  const MeshCurvatureResult c = mesh_curvature(s.mesh);
  const Eigen::MatrixXd LX = L * Eigen::MatrixXd(s.mesh.V);
  for (int i = 0; i < s.mesh.num_vertices(); ++i)
    EXPECT_NEAR(LX.row(i).norm() / (2 * c.area[i]) / 2, std::abs(c.H[i]), 1e-12);
}

TEST(LaplaceBeltrami, BelkinKeepsPosAndViolatesLoc) {
  const TriMesh m = irregular_planar(8);
  LaplaceOptions o;
  o.belkin_t = std::pow(1.5 / 8, 2);
  const Sparse L = laplace_beltrami(m, LaplaceWeights::belkin, o);
  const auto [non_edges, min_w] = non_edges_and_min_weight(m, L);
  EXPECT_GT(non_edges, 1000);  // weights between vertices that share no edge
  EXPECT_GT(min_w, 0);
  // The weight of a pair two rings apart is the kernel formula itself.
  const int i = 4 * 9 + 4, j = 4 * 9 + 6;  // grid_disc rows: (x index) * (n+1) + y index, not adjacent
  ASSERT_NE(L.coeff(i, j), 0);
  // Its weights scale with the neighbour's area, and areas differ on the irregular mesh: no (Sym).
  EXPECT_GT(asymmetry(L), 1e-3 * std::abs(L.coeff(i, i)));
  // Its weight is the seed's formula with h = t: 1/(4 pi t^2) * (area of j / 3) * exp(-d^2 / (4t)).
  double bary_j = 0;
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      if (m.F(f, k) == j) {
        const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
        bary_j += 0.5 * (b - a).cross(c - a).norm() / 3;
      }
  const double d2 = (m.V.row(i) - m.V.row(j)).squaredNorm();
  EXPECT_NEAR(L.coeff(i, j),
              bary_j * std::exp(-d2 / (4 * o.belkin_t)) / (4 * std::numbers::pi * o.belkin_t * o.belkin_t),
              1e-9 * std::abs(L.coeff(i, j)));
}

TEST(LaplaceBeltrami, RejectsBadInput) {
  TriMesh m = test::tetrahedron();
  m.F(0, 0) = -1;
  for (LaplaceWeights w : kAll) EXPECT_THROW(laplace_beltrami(m, w), InvalidInput) << to_string(w);
  LaplaceOptions o;
  o.belkin_t = -1;
  EXPECT_THROW(laplace_beltrami(test::tetrahedron(), LaplaceWeights::belkin, o), InvalidInput);
  o.belkin_t = 0;
  o.belkin_cutoff = 1;
  EXPECT_THROW(laplace_beltrami(test::tetrahedron(), LaplaceWeights::belkin, o), InvalidInput);
  o.belkin_cutoff = 1e-4;
  o.belkin_t = 1e-30;
  EXPECT_THROW(laplace_beltrami(test::tetrahedron(), LaplaceWeights::belkin, o), InvalidInput);
}

}  // namespace
}  // namespace unfurl
