// What the GPU must receive when a piece is re-flattened (plan_chart_uploads), decided by chart
// identity. Real flattenings of the sphere with two picked pieces: changing one piece's threshold
// uploads only that piece; the other is kept, moved at most; deleting a piece keeps the other's
// buffers; re-relaxing keeps the triangles and rewrites only the UVs.
#include "buffer_update.h"

#include <gtest/gtest.h>

#include <numbers>

#include "flatten_job.h"

namespace unfurl::viewer {
namespace {

using Family = InitialCurve::Family;
using Kind = ChartUpload::Kind;

FlattenInput two_pieces(const std::string& method = "geodesic") {
  FlattenInput in;
  in.surface = SurfaceSpec{"sphere", {}, 33, 17};
  in.method = method;
  in.pieces.auto_cover = false;
  add_piece(in.pieces, {Family::U, 8, 0, -1}, {0.05, 0.05});
  add_piece(in.pieces, {Family::U, 24, 0, -1}, {0.05, 0.05});
  return in;
}

std::vector<HeldChart> held_of(const std::vector<Chart>& charts) {
  std::vector<HeldChart> h;
  for (const Chart& c : charts) h.push_back({c.id, c.faces_id, c.placement});
  return h;
}

TEST(PlanChartUploads, TheSameFlatteningIsKeptWhereItIs) {
  const Flattening a = run_flatten_job(two_pieces(), nullptr).flat;
  const Flattening again = run_flatten_job(two_pieces(), nullptr).flat;  // a new run: ids are stable
  ASSERT_EQ(a.charts.size(), 2u);
  const std::vector<ChartUpload> p = plan_chart_uploads(held_of(a.charts), again.charts);
  for (size_t k = 0; k < p.size(); ++k) {
    EXPECT_EQ(p[k].kind, Kind::keep);
    EXPECT_EQ(p[k].held, static_cast<int>(k));
    EXPECT_EQ(again.charts[k].mesh.UV, a.charts[k].mesh.UV);  // the same id holds the same mesh
  }
  EXPECT_EQ(describe_uploads(p, held_of(a.charts), again.charts), "unchanged");
}

TEST(PlanChartUploads, ATurnedChartKeepsItsBuffersAndCountsAsMoved) {
  const Flattening a = run_flatten_job(two_pieces(), nullptr).flat;
  Flattening turned = a;
  turned.charts[1].placement.rotation = std::numbers::pi;  // issue 15's nesting turns pieces by 180 degrees
  const std::vector<ChartUpload> p = plan_chart_uploads(held_of(a.charts), turned.charts);
  EXPECT_EQ(p[1].kind, Kind::keep);  // the same chart: its buffers stay, the placement turns it
  EXPECT_EQ(describe_uploads(p, held_of(a.charts), turned.charts),
            "uploaded 0 of 2 pieces (0 faces), UVs rewritten 0, moved 1, unchanged 1");
}

TEST(PlanChartUploads, AThresholdChangeOfOnePieceUploadsOnlyThatPiece) {
  FlattenInput in = two_pieces();
  const FlattenOutput before = run_flatten_job(in, nullptr);
  in.pieces.specs[1].grow = GrowOptions{0.3, 0.3};  // the slider drag of the pieces panel
  in.reuse = before.source;
  const FlattenOutput after = run_flatten_job(in, nullptr);
  const std::vector<Chart>&a = before.flat.charts, &b = after.flat.charts;
  ASSERT_EQ(b.size(), 2u);
  ASSERT_GT(b[1].mesh.num_faces(), a[1].mesh.num_faces());  // it grew
  const std::vector<ChartUpload> p = plan_chart_uploads(held_of(a), b);
  EXPECT_EQ(p[0].kind, Kind::keep);  // its triangles and shape are the same; the layout may move it
  EXPECT_EQ(p[0].held, 0);
  EXPECT_EQ(b[0].mesh.UV, a[0].mesh.UV);  // in its own frame it did not change: only its placement did
  EXPECT_EQ(p[1].kind, Kind::upload);
  const std::string line = describe_uploads(p, held_of(a), b);
  EXPECT_EQ(line.rfind("uploaded 1 of 2 pieces (" + std::to_string(b[1].mesh.num_faces()) + " faces)", 0), 0u) << line;
}

TEST(PlanChartUploads, DeletingAPieceKeepsTheBuffersOfTheOthers) {
  FlattenInput in = two_pieces();
  const FlattenOutput before = run_flatten_job(in, nullptr);
  in.pieces.specs.erase(in.pieces.specs.begin());
  in.reuse = before.source;
  const Flattening b = run_flatten_job(in, nullptr).flat;
  ASSERT_EQ(b.charts.size(), 1u);
  const std::vector<ChartUpload> p = plan_chart_uploads(held_of(before.flat.charts), b.charts);
  EXPECT_EQ(p[0].kind, Kind::keep);
  EXPECT_EQ(p[0].held, 1);  // matched by identity: the old piece 1 is the new piece 0
}

TEST(PlanChartUploads, ReRelaxingKeepsTheTrianglesAndRewritesOnlyTheUvs) {
  FlattenInput in = two_pieces("relax");
  in.options.relax.max_iterations = 0;
  const FlattenOutput before = run_flatten_job(in, nullptr);
  in.options.relax.max_iterations = 3;
  in.options.relax.variation_threshold = 0;
  in.reuse = before.source;
  const FlattenOutput after = run_flatten_job(in, nullptr);
  const std::vector<ChartUpload> p = plan_chart_uploads(held_of(before.flat.charts), after.flat.charts);
  ASSERT_EQ(p.size(), 2u);
  for (size_t k = 0; k < p.size(); ++k) {
    EXPECT_EQ(p[k].kind, Kind::rewrite_uv) << k;
    EXPECT_EQ(p[k].held, static_cast<int>(k));
    EXPECT_EQ(after.flat.charts[k].mesh.F, before.flat.charts[k].mesh.F);
    EXPECT_NE(after.flat.charts[k].mesh.UV, before.flat.charts[k].mesh.UV);
  }
}

TEST(PlanChartUploads, NothingHeldMeansEveryPieceIsUploadedAndEachHeldChartServesOnce) {
  const Flattening a = run_flatten_job(two_pieces(), nullptr).flat;
  for (const ChartUpload& u : plan_chart_uploads({}, a.charts)) EXPECT_EQ(u.kind, Kind::upload);
  const std::vector<Chart> twice = {a.charts[0], a.charts[0]};  // two charts with one identity
  const std::vector<ChartUpload> p = plan_chart_uploads(held_of({a.charts[0]}), twice);
  EXPECT_EQ(p[0].kind, Kind::keep);
  EXPECT_EQ(p[1].kind, Kind::upload);
}

}  // namespace
}  // namespace unfurl::viewer
