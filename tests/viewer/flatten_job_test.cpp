#include "flatten_job.h"

#include <gtest/gtest.h>

#include <set>

#include "buffer_update.h"
#include "core/error.h"
#include "flatten_worker.h"

namespace unfurl::viewer {
namespace {

using Family = InitialCurve::Family;

FlattenInput sphere_input(const std::string& method = "geodesic") {
  FlattenInput in;
  in.surface = SurfaceSpec{"sphere", {}, 33, 17};
  in.method = method;
  return in;
}

TEST(FlattenJob, APickedCurveComesFirstAndTheAutomaticRuleCoversTheRest) {
  FlattenInput in = sphere_input();
  add_piece(in.pieces, {Family::U, 10, 0, -1}, {0.01, 0.01});
  const FlattenOutput out = run_flatten_job(in, nullptr);
  ASSERT_GE(out.stats.size(), 2u);
  EXPECT_EQ(out.stats[0].figures.initial_curve, "u=10:0-16");  // resolved to the whole curve
  EXPECT_FALSE(out.stats[0].automatic);
  for (size_t k = 1; k < out.stats.size(); ++k) EXPECT_TRUE(out.stats[k].automatic);
  EXPECT_TRUE(out.pieces[0].rect.contains(10, 0));
  // Every quad is covered once: the pieces' triangles add up to the grid's (less the collapsed ones).
  int triangles = 0;
  for (const PieceStats& s : out.stats) triangles += s.distortion.triangles + s.distortion.degenerate;
  EXPECT_EQ(triangles, out.flat.mesh.num_faces());
  EXPECT_EQ(out.flat.num_pieces, static_cast<int>(out.stats.size()));
  // Bennis' metric stays under the piece's thresholds except for the one minimum strip.
  if (out.pieces[0].rect.ni() > 2) {
    EXPECT_LE(out.stats[0].metric.max, 0.01);
  }
  EXPECT_GE(out.stats[0].metric.max, out.stats[0].metric.mean);
  EXPECT_GT(out.stats[0].metric.max, 0.0);  // a sphere is not developable
}

TEST(FlattenJob, WithoutAutomaticCoverOnlyThePickedPiecesAreFlattened) {
  FlattenInput in = sphere_input();
  in.pieces.auto_cover = false;
  FlattenOutput none = run_flatten_job(in, nullptr);
  EXPECT_EQ(none.flat.mesh.num_faces(), 0);
  EXPECT_TRUE(none.stats.empty());
  add_piece(in.pieces, {Family::U, 4, 0, -1}, {0.02, 0.02});
  add_piece(in.pieces, {Family::U, 20, 0, -1}, {0.0, 0.0});
  const FlattenOutput two = run_flatten_job(in, nullptr);
  ASSERT_EQ(two.stats.size(), 2u);
  EXPECT_LE(two.pieces[1].rect.ni(), 2);  // zero thresholds: the one minimum strip
  EXPECT_GT(two.pieces[0].rect.ni(), two.pieces[1].rect.ni());
}

TEST(FlattenJob, RelaxRecordsDispersionPerIterationAndTimesEachPiece) {
  FlattenInput in = sphere_input("relax");
  in.relax.max_iterations = 4;
  in.relax.variation_threshold = 0;
  in.pieces.auto_cover = false;
  add_piece(in.pieces, {Family::U, 8, 0, -1}, {0.05, 0.05});
  const FlattenOutput out = run_flatten_job(in, nullptr);
  ASSERT_EQ(out.stats.size(), 1u);
  const PieceStats& s = out.stats[0];
  EXPECT_EQ(s.figures.dispersion.size(), static_cast<size_t>(s.figures.iterations) + 1);
  EXPECT_GE(s.figures.iterations, 1);
  EXPECT_EQ(s.figures.metric, "C(C_i.)");
  EXPECT_EQ(s.figures.triangles, out.flat.mesh.num_faces());
  EXPECT_GE(s.ms, 0.0);
  EXPECT_GT(s.distortion.triangles, 0);
  EXPECT_GT(s.distortion.homogeneity, 0.0);
  EXPECT_LE(s.distortion.homogeneity, 1.0);
}

TEST(FlattenJob, ReRelaxingAPieceKeepsItsTrianglesSoOnlyUvRowsAreUploaded) {
  // Issue 5: new relaxation options re-flatten the piece over the same rectangle; the GPU update is
  // then a rewrite of that piece's UVs, not a new mesh.
  FlattenInput in = sphere_input("relax");
  in.pieces.auto_cover = false;
  add_piece(in.pieces, {Family::U, 8, 0, -1}, {0.05, 0.05});
  in.relax.max_iterations = 0;
  const FlattenOutput a = run_flatten_job(in, nullptr);
  in.relax.max_iterations = 3;
  in.relax.variation_threshold = 0;
  in.reuse = a.source;
  const FlattenOutput b = run_flatten_job(in, nullptr);
  EXPECT_EQ(b.source, a.source);  // same surface and grid: not sampled again
  const std::vector<PieceMesh> pa = split_pieces(a.flat), pb = split_pieces(b.flat);
  const std::vector<PieceUpload> u = plan_piece_uploads({&pa[0]}, pb, translation_tolerance(pb));
  ASSERT_EQ(u.size(), 1u);
  EXPECT_EQ(u[0].kind, PieceUpload::Kind::rewrite_uv);
  EXPECT_EQ(u[0].held, 0);
}

TEST(FlattenJob, SourceIsReusedOnlyForTheSameSpec) {
  FlattenInput in = sphere_input();
  const auto a = load_source(in);
  in.reuse = a;
  EXPECT_EQ(load_source(in), a);
  in.surface->nu = 21;
  const auto b = load_source(in);
  EXPECT_NE(b, a);
  EXPECT_EQ(b->grid->nu, 21);
  in.surface = SurfaceSpec{"torus", {}, 0, 0};  // the default grid
  const auto t = load_source(in);
  EXPECT_EQ(t->grid->nu, t->spec->nu);
  EXPECT_GT(t->spec->nu, 0);
  in.reuse = t;
  EXPECT_EQ(load_source(in), t);
  in.surface->params["tube"] = 10;
  EXPECT_NE(load_source(in), t);
}

TEST(FlattenJob, MissingMeshFileThrowsIoErrorNamingIt) {
  FlattenInput in;
  in.mesh_path = "/nonexistent/file.obj";
  in.method = "catmull";
  try {
    run_flatten_job(in, nullptr);
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/file.obj"), std::string::npos);
  }
}

TEST(FlattenJob, ClashingPickThrowsInvalidInput) {
  FlattenInput in = sphere_input();
  add_piece(in.pieces, {Family::U, 10, 0, -1}, {0.5, 0.5});  // grows over everything
  add_piece(in.pieces, {Family::U, 12, 0, -1}, {0.5, 0.5});
  EXPECT_THROW(run_flatten_job(in, nullptr), InvalidInput);
}

TEST(FlattenWorker, ANewerRequestSupersedesTheRunningOneAndOnlyItsOutcomeIsReported) {
  FlattenWorker w;
  FlattenInput first = sphere_input("geodesic");
  FlattenInput second = sphere_input("revolution");
  w.request(first);
  w.request(second);
  EXPECT_TRUE(w.busy());
  const auto o = w.wait();
  EXPECT_FALSE(w.busy());
  ASSERT_TRUE(o);
  ASSERT_TRUE(o->output) << o->error;
  EXPECT_EQ(o->output->flat.method, "revolution");
  EXPECT_FALSE(w.poll());
}

TEST(FlattenWorker, ErrorsComeBackAsOneLineInsteadOfThrowing) {
  FlattenWorker w;
  FlattenInput in;
  in.mesh_path = "/nonexistent/file.off";
  w.request(in);
  const auto o = w.wait();
  ASSERT_TRUE(o);
  EXPECT_FALSE(o->output);
  EXPECT_FALSE(o->cancelled);
  EXPECT_NE(o->error.find("/nonexistent/file.off"), std::string::npos);
  EXPECT_EQ(o->error.find('\n'), std::string::npos);
}

}  // namespace
}  // namespace unfurl::viewer
