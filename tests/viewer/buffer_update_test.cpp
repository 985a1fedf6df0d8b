// Issue 5: what the GPU must receive when a piece is re-flattened (plan_piece_uploads). Real
// flattenings of the sphere with two picked pieces: changing one piece's threshold uploads only that
// piece; the other is kept, moved at most; deleting a piece keeps the other's buffers; re-relaxing
// keeps the triangles and rewrites only the UVs.
#include "buffer_update.h"

#include <gtest/gtest.h>

#include "flatten_job.h"

namespace unfurl::viewer {
namespace {

using Family = InitialCurve::Family;
using Kind = PieceUpload::Kind;

FlattenInput two_pieces(const std::string& method = "geodesic") {
  FlattenInput in;
  in.surface = SurfaceSpec{"sphere", {}, 33, 17};
  in.method = method;
  in.pieces.auto_cover = false;
  add_piece(in.pieces, {Family::U, 8, 0, -1}, {0.05, 0.05});
  add_piece(in.pieces, {Family::U, 24, 0, -1}, {0.05, 0.05});
  return in;
}

std::vector<const PieceMesh*> pointers(const std::vector<PieceMesh>& v) {
  std::vector<const PieceMesh*> p;
  for (const PieceMesh& m : v) p.push_back(&m);
  return p;
}

std::vector<PieceUpload> plan(const std::vector<PieceMesh>& held, const std::vector<PieceMesh>& next) {
  return plan_piece_uploads(pointers(held), next, translation_tolerance(next));
}

TEST(PlanPieceUploads, TheSameFlatteningIsKeptWhereItIs) {
  const std::vector<PieceMesh> a = split_pieces(run_flatten_job(two_pieces(), nullptr).flat);
  ASSERT_EQ(a.size(), 2u);
  const std::vector<PieceUpload> p = plan(a, a);
  for (size_t k = 0; k < p.size(); ++k) {
    EXPECT_EQ(p[k].kind, Kind::keep);
    EXPECT_EQ(p[k].held, static_cast<int>(k));
    EXPECT_TRUE(p[k].shift.isZero(0.0));
  }
  EXPECT_EQ(describe_uploads(p, a), "unchanged");
}

TEST(PlanPieceUploads, AThresholdChangeOfOnePieceUploadsOnlyThatPiece) {
  FlattenInput in = two_pieces();
  const FlattenOutput before = run_flatten_job(in, nullptr);
  in.pieces.specs[1].grow = GrowOptions{0.3, 0.3};  // the slider drag of the pieces panel
  in.reuse = before.source;
  const FlattenOutput after = run_flatten_job(in, nullptr);
  const std::vector<PieceMesh> a = split_pieces(before.flat), b = split_pieces(after.flat);
  ASSERT_EQ(b.size(), 2u);
  ASSERT_GT(b[1].mesh.num_faces(), a[1].mesh.num_faces());  // it grew
  const std::vector<PieceUpload> p = plan(a, b);
  EXPECT_EQ(p[0].kind, Kind::keep);  // its triangles and shape are the same; the layout may move it
  EXPECT_EQ(p[0].held, 0);
  // The shift is exactly what the layout moved it by.
  const Eigen::Vector2d moved = (b[0].mesh.UV.row(0) - a[0].mesh.UV.row(0)).transpose();
  EXPECT_NEAR((p[0].shift - moved).norm(), 0.0, 1e-12);
  EXPECT_EQ(p[1].kind, Kind::upload);
  const std::string line = describe_uploads(p, b);
  EXPECT_EQ(line.rfind("uploaded 1 of 2 pieces (" + std::to_string(b[1].mesh.num_faces()) + " faces)", 0), 0u)
      << line;
}

TEST(PlanPieceUploads, DeletingAPieceKeepsTheBuffersOfTheOthers) {
  FlattenInput in = two_pieces();
  const FlattenOutput before = run_flatten_job(in, nullptr);
  in.pieces.specs.erase(in.pieces.specs.begin());
  in.reuse = before.source;
  const std::vector<PieceMesh> a = split_pieces(before.flat);
  const std::vector<PieceMesh> b = split_pieces(run_flatten_job(in, nullptr).flat);
  ASSERT_EQ(b.size(), 1u);
  const std::vector<PieceUpload> p = plan(a, b);
  EXPECT_EQ(p[0].kind, Kind::keep);
  EXPECT_EQ(p[0].held, 1);  // matched by content: the old piece 1 is the new piece 0
}

TEST(PlanPieceUploads, ReRelaxingKeepsTheTrianglesAndRewritesOnlyTheUvs) {
  FlattenInput in = two_pieces("relax");
  in.relax.max_iterations = 0;
  const FlattenOutput before = run_flatten_job(in, nullptr);
  in.relax.max_iterations = 3;
  in.relax.variation_threshold = 0;
  in.reuse = before.source;
  const FlattenOutput after = run_flatten_job(in, nullptr);
  const std::vector<PieceUpload> p = plan(split_pieces(before.flat), split_pieces(after.flat));
  ASSERT_EQ(p.size(), 2u);
  for (size_t k = 0; k < p.size(); ++k) {
    EXPECT_EQ(p[k].kind, Kind::rewrite_uv) << k;
    EXPECT_EQ(p[k].held, static_cast<int>(k));
  }
}

TEST(PlanPieceUploads, NothingHeldMeansEveryPieceIsUploadedAndEachHeldPieceServesOnce) {
  const std::vector<PieceMesh> a = split_pieces(run_flatten_job(two_pieces(), nullptr).flat);
  for (const PieceUpload& u : plan({}, a)) EXPECT_EQ(u.kind, Kind::upload);
  const std::vector<PieceMesh> twice = {a[0], a[0]};  // two pieces with the same triangles
  const std::vector<PieceUpload> p = plan({a[0]}, twice);
  EXPECT_EQ(p[0].kind, Kind::keep);
  EXPECT_EQ(p[1].kind, Kind::upload);
}

}  // namespace
}  // namespace unfurl::viewer
