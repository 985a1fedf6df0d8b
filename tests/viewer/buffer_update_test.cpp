#include "buffer_update.h"

#include <gtest/gtest.h>

namespace unfurl::viewer {
namespace {

TriMesh two_triangles() {
  TriMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 2, 3;
  m.UV.resize(6, 2);
  m.UV << 0, 0, 1, 0, 1, 1, 5, 5, 6, 6, 5, 6;
  m.FUV.resize(2, 3);
  m.FUV << 0, 1, 2, 3, 4, 5;
  return m;
}

TEST(PlanBufferUpdate, IdenticalMeshesNeedNoUpload) {
  const TriMesh m = two_triangles();
  const Eigen::VectorXi piece = Eigen::Vector2i(0, 1);
  EXPECT_EQ(plan_buffer_update(m, piece, m, piece).kind, BufferUpdate::Kind::none);
}

TEST(PlanBufferUpdate, MovedUvsOfOnePieceGiveTheSpanOfTheirRowsOnly) {
  const TriMesh m = two_triangles();
  TriMesh n = m;
  n.UV.row(4) << 7, 7;
  n.UV.row(3) << 5.5, 5;
  const Eigen::VectorXi piece = Eigen::Vector2i(0, 1);
  const BufferUpdate u = plan_buffer_update(m, piece, n, piece);
  EXPECT_EQ(u.kind, BufferUpdate::Kind::uv_span);
  EXPECT_EQ(u.first_uv, 3);
  EXPECT_EQ(u.count, 2);
}

TEST(PlanBufferUpdate, ChangedTrianglesPiecesOrSizesNeedAFullUpload) {
  const TriMesh m = two_triangles();
  const Eigen::VectorXi piece = Eigen::Vector2i(0, 1);
  TriMesh f = m;
  f.F.row(1) << 0, 3, 2;
  EXPECT_EQ(plan_buffer_update(m, piece, f, piece).kind, BufferUpdate::Kind::full);
  EXPECT_EQ(plan_buffer_update(m, piece, m, Eigen::Vector2i(0, 0)).kind, BufferUpdate::Kind::full);
  TriMesh fewer = m;
  fewer.UV.conservativeResize(5, 2);
  EXPECT_EQ(plan_buffer_update(m, piece, fewer, piece).kind, BufferUpdate::Kind::full);
  TriMesh empty;
  EXPECT_EQ(plan_buffer_update(empty, Eigen::VectorXi(), empty, Eigen::VectorXi()).kind, BufferUpdate::Kind::full);
}

}  // namespace
}  // namespace unfurl::viewer
