#include "core/mesh/topology.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/error.h"
#include "support/small_meshes.h"

namespace unfurl {
namespace {

using test::cube_with_seams;
using test::grid_disc;
using test::pinched_fans;
using test::tetrahedron;
using test::torus;
using test::two_components;
using test::unit_square;

/// 3x3 grid with its centre quad removed: an annulus (outer loop 12, inner loop 4).
TriMesh annulus() {
  TriMesh g = grid_disc(3);
  TriMesh m = g;
  m.F.resize(g.F.rows() - 2, 3);
  int r = 0;
  for (int f = 0; f < g.F.rows(); ++f) {
    if (f == 8 || f == 9) continue;  // quad (1,1): faces 2*(1*3+1) and +1
    m.F.row(r++) = g.F.row(f);
  }
  m.FUV = m.F;
  return m;
}

bool is_edge_with_valence(const EdgeTopology& t, int a, int b, int valence) {
  for (int e = 0; e < t.num_edges(); ++e) {
    if (t.E(e, 0) == std::min(a, b) && t.E(e, 1) == std::max(a, b)) return t.valence(e) == valence;
  }
  return false;
}

TEST(Topology, TetrahedronHasSixEdgesEachWithTwoFacesAndEulerCharacteristicTwo) {
  const TriMesh m = tetrahedron();
  const EdgeTopology t = edge_topology(m);
  EXPECT_EQ(t.num_edges(), 6);
  for (int e = 0; e < t.num_edges(); ++e) EXPECT_EQ(t.valence(e), 2);
  EXPECT_EQ(euler_characteristic(m), 2);
  EXPECT_TRUE(boundary_loops(m).empty());
}

TEST(Topology, EdgesAreUniqueSortedAndFaceSidesPointToTheirEdge) {
  const TriMesh m = grid_disc(5);
  const EdgeTopology t = edge_topology(m);
  EXPECT_EQ(t.num_edges(), 3 * 5 * 5 + 2 * 5);
  for (int e = 0; e < t.num_edges(); ++e) {
    EXPECT_LT(t.E(e, 0), t.E(e, 1));
    if (e > 0) {
      EXPECT_TRUE(std::pair(t.E(e - 1, 0), t.E(e - 1, 1)) < std::pair(t.E(e, 0), t.E(e, 1)));
    }
  }
  for (int f = 0; f < m.num_faces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int e = t.FE(f, k);
      ASSERT_GE(e, 0);
      const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
      EXPECT_EQ(t.E(e, 0), std::min(a, b));
      EXPECT_EQ(t.E(e, 1), std::max(a, b));
      const auto first = t.edge_halfedges.begin() + t.edge_start[e];
      const auto last = t.edge_halfedges.begin() + t.edge_start[e + 1];
      EXPECT_NE(std::find(first, last, 3 * f + k), last);
    }
  }
  int boundary = 0;
  for (int e = 0; e < t.num_edges(); ++e) boundary += t.valence(e) == 1;
  EXPECT_EQ(boundary, 4 * 5);
}

TEST(Topology, FindEdgeGivesEveryFaceSidesEdgeEitherWayAndMinusOneForUnjoinedVertices) {
  const TriMesh m = grid_disc(5);
  const EdgeTopology t = edge_topology(m);
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
      EXPECT_EQ(t.find_edge(a, b), t.FE(f, k));
      EXPECT_EQ(t.find_edge(b, a), t.FE(f, k));
    }
  std::set<std::pair<int, int>> joined;
  for (int e = 0; e < t.num_edges(); ++e) joined.insert({t.E(e, 0), t.E(e, 1)});
  int unjoined = 0;
  for (int a = 0; a < m.num_vertices(); ++a)
    for (int b = a; b < m.num_vertices() + 1; ++b)  // b = a and b past the last vertex are never joined
      if (!joined.count({a, b})) {
        EXPECT_EQ(t.find_edge(a, b), -1) << a << "-" << b;
        ++unjoined;
      }
  EXPECT_GT(unjoined, 0);
}

TEST(Topology, RepeatedIndexSideIsNotAnEdge) {
  TriMesh m = unit_square();
  m.F.row(1) << 0, 0, 3;
  const EdgeTopology t = edge_topology(m);
  EXPECT_EQ(t.FE(1, 0), -1);
  EXPECT_GE(t.FE(1, 1), 0);
  EXPECT_EQ(t.num_edges(), 4);  // 0-1, 0-2, 0-3, 1-2
}

TEST(Topology, DiscHasEulerCharacteristicOneAndTorusZero) {
  EXPECT_EQ(euler_characteristic(unit_square()), 1);
  EXPECT_EQ(euler_characteristic(grid_disc(7)), 1);
  EXPECT_EQ(euler_characteristic(torus(8, 5)), 0);
  EXPECT_EQ(euler_characteristic(cube_with_seams()), 2);
}

TEST(Topology, EulerCharacteristicCountsIsolatedVertices) {
  TriMesh m = tetrahedron();
  m.V.conservativeResize(5, 3);
  m.V.row(4) << 9, 9, 9;
  EXPECT_EQ(euler_characteristic(m), 3);
}

TEST(Topology, SquareBoundaryLoopHasFourVerticesCounterClockwise) {
  const TriMesh m = unit_square();
  const auto loops = boundary_loops(m);
  ASSERT_EQ(loops.size(), 1u);
  ASSERT_EQ(loops[0].size(), 4u);
  EXPECT_EQ(std::set<int>(loops[0].begin(), loops[0].end()), (std::set<int>{0, 1, 2, 3}));
  double area2 = 0;  // shoelace: positive for counter-clockwise
  for (std::size_t i = 0; i < 4; ++i) {
    const int a = loops[0][i], b = loops[0][(i + 1) % 4];
    area2 += m.V(a, 0) * m.V(b, 1) - m.V(b, 0) * m.V(a, 1);
  }
  EXPECT_DOUBLE_EQ(area2, 2.0);
}

TEST(Topology, GridBoundaryLoopVisitsEveryBoundaryEdgeInOrder) {
  const int n = 6;
  const TriMesh m = grid_disc(n);
  const EdgeTopology t = edge_topology(m);
  const auto loops = boundary_loops(m, t);
  ASSERT_EQ(loops.size(), 1u);
  const auto& loop = loops[0];
  ASSERT_EQ(loop.size(), static_cast<std::size_t>(4 * n));
  for (std::size_t i = 0; i < loop.size(); ++i) {
    EXPECT_TRUE(is_edge_with_valence(t, loop[i], loop[(i + 1) % loop.size()], 1)) << i;
  }
  EXPECT_EQ(std::set<int>(loop.begin(), loop.end()).size(), loop.size());
}

TEST(Topology, AnnulusHasTwoBoundaryLoops) {
  const auto loops = boundary_loops(annulus());
  ASSERT_EQ(loops.size(), 2u);
  std::vector<std::size_t> sizes = {loops[0].size(), loops[1].size()};
  std::sort(sizes.begin(), sizes.end());
  EXPECT_EQ(sizes, (std::vector<std::size_t>{4, 12}));
  EXPECT_EQ(euler_characteristic(annulus()), 0);
}

TEST(Topology, PinchedVertexSplitsBoundaryIntoTwoSimpleLoops) {
  const auto loops = boundary_loops(pinched_fans());
  ASSERT_EQ(loops.size(), 2u);
  for (const auto& loop : loops) {
    EXPECT_EQ(loop.size(), 5u);
    EXPECT_EQ(std::set<int>(loop.begin(), loop.end()).size(), 5u);
    EXPECT_NE(std::find(loop.begin(), loop.end(), 0), loop.end());
  }
}

TEST(Topology, BoundaryAroundANonManifoldEdgeIsOneLoopAndOneOpenArc) {
  const TriMesh m = test::bowtie_edge();
  const EdgeTopology t = edge_topology(m);
  const auto loops = boundary_loops(m, t);
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_EQ(loops[0].size(), 4u);  // 2 -> 0 -> 3 -> 1 -> back to 2
  ASSERT_EQ(loops[1].size(), 3u);  // the arc 1 - 4 - 0 around the third face
  EXPECT_EQ(loops[1][1], 4);
  EXPECT_EQ(std::set<int>({loops[1][0], loops[1][2]}), (std::set<int>{0, 1}));
  for (std::size_t i = 0; i + 1 < loops[1].size(); ++i)
    EXPECT_TRUE(is_edge_with_valence(t, loops[1][i], loops[1][i + 1], 1));
}

TEST(Topology, MoebiusStripHasOneBoundaryLoopOfTwelveVertices) {
  const auto loops = boundary_loops(test::moebius_strip());
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 12u);
}

TEST(Topology, ComponentsSeparateDisjointPieces) {
  const TriMesh m = two_components();
  const ComponentsResult c = connected_components(m);
  EXPECT_EQ(c.count, 2);
  for (int f = 0; f < 4; ++f) EXPECT_EQ(c.face_component[f], 0);
  EXPECT_EQ(c.face_component[4], 1);
  EXPECT_EQ(c.face_component[5], 1);
  EXPECT_EQ(connected_components(m, {FaceConnectivity::shared_vertex}).count, 2);
}

TEST(Topology, PinchedFansAreTwoEdgeComponentsButOneVertexComponent) {
  const TriMesh m = pinched_fans();
  EXPECT_EQ(connected_components(m, {FaceConnectivity::shared_edge}).count, 2);
  EXPECT_EQ(connected_components(m, {FaceConnectivity::shared_vertex}).count, 1);
}

TEST(Topology, CubeSeamsAreTheSevenCutEdgesOfItsNet) {
  const TriMesh m = cube_with_seams();
  EXPECT_EQ(m.UV.rows(), 14);
  const MatrixX2i S = seam_edges(m);
  ASSERT_EQ(S.rows(), 7);
  for (int i = 0; i < S.rows(); ++i) {
    // Cube edges join vertices differing in one coordinate bit; diagonals differ in two.
    const int diff = S(i, 0) ^ S(i, 1);
    EXPECT_TRUE(diff == 1 || diff == 2 || diff == 4) << S(i, 0) << "-" << S(i, 1);
  }
}

TEST(Topology, SeamsOfASingleChartAreItsBoundary) {
  const TriMesh m = grid_disc(4);
  const EdgeTopology t = edge_topology(m);
  const std::vector<int> ids = seam_edge_ids(m, t);
  EXPECT_EQ(ids.size(), 16u);
  for (const int e : ids) EXPECT_EQ(t.valence(e), 1);
  TriMesh no_uv = m;
  no_uv.UV.resize(0, 2);
  no_uv.FUV.resize(0, 3);
  EXPECT_EQ(seam_edges(no_uv).rows(), 16);
}

TEST(Topology, SplitUvAlongSharedEdgeMakesItASeam) {
  TriMesh m = unit_square();
  m.UV.conservativeResize(6, 2);
  m.UV.row(4) = m.UV.row(0);
  m.UV.row(5) = m.UV.row(2);
  m.FUV.row(1) << 4, 5, 3;  // face (0,2,3) uses copies of UVs 0 and 2
  const MatrixX2i S = seam_edges(m);
  EXPECT_EQ(S.rows(), 5);
  bool diagonal = false;
  for (int i = 0; i < S.rows(); ++i) diagonal |= S(i, 0) == 0 && S(i, 1) == 2;
  EXPECT_TRUE(diagonal);
}

TEST(Topology, RejectsOutOfRangeFaceIndexWithoutReadingIt) {
  TriMesh m = unit_square();
  m.F(1, 2) = 7;
  try {
    edge_topology(m);
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("face 1 corner 2 has vertex index 7 out of range (4 vertices)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(boundary_loops(m), InvalidInput);
  EXPECT_THROW(connected_components(m), InvalidInput);
  EXPECT_THROW(seam_edges(m), InvalidInput);
  m.F(1, 2) = -1;
  EXPECT_THROW(euler_characteristic(m), InvalidInput);
}

// Correctness at a million triangles; the speed is measured by BM_EdgeTopology in bench/.
TEST(Topology, BuildsEdgesOfAMillionTriangleGrid) {
  const int n = 708;  // 2 * 708^2 = 1,002,528 triangles
  const TriMesh m = grid_disc(n);
  ASSERT_GT(m.num_faces(), 1000000);
  const EdgeTopology t = edge_topology(m);
  const auto loops = boundary_loops(m, t);
  const auto comps = connected_components(m, t);
  EXPECT_EQ(t.num_edges(), 3 * n * n + 2 * n);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), static_cast<std::size_t>(4 * n));
  EXPECT_EQ(comps.count, 1);
}

}  // namespace
}  // namespace unfurl
