#include "core/geometry/vertex_normals.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <limits>
#include <vector>

#include "core/error.h"
#include "support/small_meshes.h"

namespace unfurl {
namespace {

// Vertex 0 in a large face (area 50, normal +z) and a small one (area 5 sqrt 2, normal (0, 1, 1) / sqrt 2).
TriMesh two_unequal_faces() {
  TriMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 10, 0, 0, 0, 10, 0, 0, -1, 1;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 3, 1;
  return m;
}

TEST(VertexNormals, AreaWeightsAddTwiceTheFaceAreaTimesItsNormal) {
  const TriMesh m = two_unequal_faces();
  const MatrixX3d n = vertex_normals(m, {.weighting = NormalWeighting::area});
  const Eigen::Vector3d big(0, 0, 100);  // (b - a) x (c - a), face 0
  const Eigen::Vector3d small = Eigen::Vector3d(0, -1, 1).cross(Eigen::Vector3d(10, 0, 0));  // face 1
  EXPECT_LT((n.row(0).transpose() - (big + small).normalized()).norm(), 1e-15);
  EXPECT_LT((n.row(3).transpose() - small.normalized()).norm(), 1e-15);
  // Max's weights favour the small face at vertex 0 (its edges are short): a different normal.
  const MatrixX3d max = vertex_normals(m);
  EXPECT_GT((max.row(0) - n.row(0)).norm(), 0.1);
}

TEST(VertexNormals, OneVertexAloneEqualsItsRowBitForBit) {
  const TriMesh m = test::torus(7, 5);
  for (const NormalWeighting w : {NormalWeighting::max, NormalWeighting::area}) {
    const VertexNormalsOptions o{.weighting = w};
    const MatrixX3d all = vertex_normals(m, o);
    for (int v = 0; v < m.num_vertices(); ++v) {
      std::vector<int> faces;
      for (int f = 0; f < m.num_faces(); ++f) {
        if (m.F(f, 0) == v || m.F(f, 1) == v || m.F(f, 2) == v) faces.push_back(f);
      }
      const Eigen::Vector3d one = vertex_normal(m, v, faces, o);
      EXPECT_EQ(one.transpose(), all.row(v)) << "vertex " << v;
    }
  }
}

TEST(VertexNormals, FallbackWhereTheSumVanishes) {
  TriMesh m = two_unequal_faces();
  m.V.conservativeResize(6, 3);
  m.V.row(4) << 5, 5, 5;  // in no face
  m.V.row(5) << 20, 0, 0;
  m.F.conservativeResize(3, 3);
  m.F.row(2) << 1, 5, 5;                          // degenerate: area weights add nothing
  EXPECT_THROW(vertex_normals(m), InvalidInput);  // Max's weights need proper triangles
  const MatrixX3d zero = vertex_normals(m, {.weighting = NormalWeighting::area});
  EXPECT_EQ(zero.row(4), Eigen::RowVector3d::Zero());
  EXPECT_EQ(zero.row(5), Eigen::RowVector3d::Zero());
  const MatrixX3d up = vertex_normals(m, {.weighting = NormalWeighting::area, .fallback = {0, 0, 1}});
  EXPECT_EQ(up.row(4), Eigen::RowVector3d(0, 0, 1));
  EXPECT_EQ(up.row(5), Eigen::RowVector3d(0, 0, 1));
  const MatrixX3d without = vertex_normals(two_unequal_faces(), {.weighting = NormalWeighting::area});
  EXPECT_EQ(up.row(1), without.row(1));  // the degenerate face changes nothing at vertex 1
}

TEST(VertexNormals, BadIndicesOrCoordinatesRejected) {
  TriMesh m = two_unequal_faces();
  m.F(1, 2) = 4;
  EXPECT_THROW(vertex_normals(m, {.weighting = NormalWeighting::area}), InvalidInput);
  m = two_unequal_faces();
  m.V(3, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(vertex_normals(m, {.weighting = NormalWeighting::area}), InvalidInput);
}

}  // namespace
}  // namespace unfurl
