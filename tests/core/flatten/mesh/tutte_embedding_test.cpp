// Tutte's embedding (tutte_embedding.h): interior vertices are the weighted averages of their
// neighbours, the boundary lies on the circle by arc length, a planar mesh with its own convex
// boundary is reproduced exactly by mean-value weights (their linear precision), no triangle is
// flipped on real scans, and non-discs are refused.
#include "core/flatten/mesh/tutte_embedding.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "core/error.h"
#include "core/io/off.h"
#include "core/mesh/topology.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/sampled_grid.h"
#include "support/small_meshes.h"
#include "support/test_paths.h"

namespace unfurl {
namespace {

int flipped(const TriMesh& m, const MatrixX2d& uv) {
  int n = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    const Eigen::Vector2d e = uv.row(m.F(f, 1)) - uv.row(m.F(f, 0)), g = uv.row(m.F(f, 2)) - uv.row(m.F(f, 0));
    n += !(e.x() * g.y() - e.y() * g.x() > 0);
  }
  return n;
}

TEST(TutteEmbedding, UniformWeightsPutEachInteriorVertexAtTheMeanOfItsNeighbours) {
  TriMesh m = test::grid_disc(6);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) m.V(v, 2) = std::sin(3 * m.V(v, 0)) * m.V(v, 1);  // curved
  const MatrixX2d uv = tutte_embedding(m, {.weights = TutteWeights::uniform, .radius = 2});
  const EdgeTopology topo = edge_topology(m);
  std::vector<Eigen::Vector2d> sum(static_cast<size_t>(m.num_vertices()), Eigen::Vector2d::Zero());
  std::vector<int> deg(static_cast<size_t>(m.num_vertices()), 0);
  for (int e = 0; e < topo.num_edges(); ++e) {
    const int a = topo.E(e, 0), b = topo.E(e, 1);
    sum[static_cast<size_t>(a)] += uv.row(b).transpose();
    sum[static_cast<size_t>(b)] += uv.row(a).transpose();
    ++deg[static_cast<size_t>(a)];
    ++deg[static_cast<size_t>(b)];
  }
  const std::vector<int> loop = boundary_loops(m).front();
  std::vector<bool> on_loop(static_cast<size_t>(m.num_vertices()), false);
  for (int v : loop) on_loop[static_cast<size_t>(v)] = true;
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (on_loop[static_cast<size_t>(v)]) {
      EXPECT_NEAR(uv.row(v).norm(), 2.0, 1e-12) << v;
    } else {
      EXPECT_LT((uv.row(v).transpose() - sum[static_cast<size_t>(v)] / deg[static_cast<size_t>(v)]).norm(), 1e-12) << v;
    }
  }
  // Arc length: consecutive boundary vertices of the (planar-length) grid are equally spaced in angle
  // only where their 3D edges are equally long; the angle steps add up to one turn, counter-clockwise.
  double turn = 0;
  for (size_t b = 0; b < loop.size(); ++b) {
    const Eigen::Vector2d p = uv.row(loop[b]), q = uv.row(loop[(b + 1) % loop.size()]);
    const double step = std::atan2(p.x() * q.y() - p.y() * q.x(), p.dot(q));
    EXPECT_GT(step, 0) << b;
    turn += step;
  }
  EXPECT_NEAR(turn, 2 * std::numbers::pi, 1e-12);
  EXPECT_EQ(flipped(m, uv), 0);
}

TEST(TutteEmbedding, MeanValueWeightsReproduceAPlanarMeshFromItsOwnConvexBoundary) {
  TriMesh m = test::grid_disc(8);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.03, 0.03);
  const std::vector<int> loop = boundary_loops(m).front();
  std::vector<bool> on_loop(static_cast<size_t>(m.num_vertices()), false);
  for (int v : loop) on_loop[static_cast<size_t>(v)] = true;
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (!on_loop[static_cast<size_t>(v)]) m.V.row(v) += Eigen::RowVector3d(jitter(rng), jitter(rng), 0);
  }
  MatrixX2d boundary(static_cast<Eigen::Index>(loop.size()), 2);
  for (size_t b = 0; b < loop.size(); ++b) boundary.row(static_cast<Eigen::Index>(b)) = m.V.row(loop[b]).head<2>();
  const MatrixX2d uv = tutte_embedding(m, loop, boundary, TutteWeights::mean_value);
  EXPECT_LT((uv - MatrixX2d(m.V.leftCols<2>())).cwiseAbs().maxCoeff(), 1e-12);
  // Uniform weights have no linear precision: the jittered vertices move.
  const MatrixX2d u1 = tutte_embedding(m, loop, boundary, TutteWeights::uniform);
  EXPECT_GT((u1 - MatrixX2d(m.V.leftCols<2>())).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_EQ(flipped(m, u1), 0);
}

TEST(TutteEmbedding, NoTriangleFlipsOnCgalDiscScans) {
  const std::string dir = test::cgal_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "libcgal-demo data not installed";
  for (const char* name : {"nefertiti.off", "mushroom.off", "three_peaks.off"}) {
    const TriMesh m = read_off(dir + "/" + name);
    for (TutteWeights w : {TutteWeights::uniform, TutteWeights::mean_value}) {
      const MatrixX2d uv = tutte_embedding(m, {.weights = w});
      ASSERT_TRUE(uv.allFinite()) << name;
      EXPECT_EQ(flipped(m, uv), 0) << name << " weights " << static_cast<int>(w);
    }
  }
}

TEST(TutteEmbedding, RefusesWhatIsNotOneDisc) {
  EXPECT_THROW(tutte_embedding(test::tetrahedron()), InvalidInput);      // closed
  EXPECT_THROW(tutte_embedding(test::torus(6, 4)), InvalidInput);        // closed, genus 1
  EXPECT_THROW(tutte_embedding(test::pinched_fans()), InvalidInput);     // two boundary loops
  EXPECT_THROW(tutte_embedding(test::two_components()), InvalidInput);   // two components
  EXPECT_THROW(tutte_embedding(test::bowtie_edge()), InvalidInput);      // an edge on three faces
  EXPECT_THROW(tutte_embedding(TriMesh{}), InvalidInput);                // empty
  const TriMesh tube = grid_to_mesh(sample_grid(*make_builtin_surface("cylinder"), 9, 5));
  EXPECT_THROW(tutte_embedding(tube), InvalidInput);                     // two boundary loops
  EXPECT_THROW(tutte_embedding(test::grid_disc(2), {.radius = -1}), InvalidInput);
  // A boundary polygon that is not convex, or not the disc's loop.
  const TriMesh g = test::grid_disc(2);
  const std::vector<int> loop = boundary_loops(g).front();
  MatrixX2d star(static_cast<Eigen::Index>(loop.size()), 2);
  for (size_t b = 0; b < loop.size(); ++b) {
    const double a = 2 * std::numbers::pi * static_cast<double>(b) / static_cast<double>(loop.size());
    const double r = b % 2 ? 0.5 : 1.0;
    star.row(static_cast<Eigen::Index>(b)) << r * std::cos(a), r * std::sin(a);
  }
  EXPECT_THROW(tutte_embedding(g, loop, star), InvalidInput);
  std::vector<int> reversed(loop.rbegin(), loop.rend());
  EXPECT_THROW(tutte_embedding(g, reversed, star.colwise().reverse()), InvalidInput);
}

}  // namespace
}  // namespace unfurl
