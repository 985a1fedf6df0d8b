#include "flatten_job.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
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
  const std::vector<Chart>& charts = out.flat.charts;
  ASSERT_GE(charts.size(), 2u);
  EXPECT_EQ(describe_chart_curve(charts[0].figures.initial_curve), "u=10:0-16");  // resolved to the whole curve
  EXPECT_FALSE(charts[0].figures.automatic);
  for (size_t k = 1; k < charts.size(); ++k) EXPECT_TRUE(charts[k].figures.automatic);
  EXPECT_LE(charts[0].figures.i0, 10);
  EXPECT_GE(charts[0].figures.i1, 10);
  // Every quad is covered once: the pieces' triangles add up to the grid's (less the collapsed ones).
  int triangles = 0;
  for (const Chart& c : charts) triangles += c.figures.distortion.triangles + c.figures.distortion.degenerate;
  EXPECT_EQ(triangles, assembled_mesh(out.flat).num_faces());
  EXPECT_EQ(out.flat.num_pieces, static_cast<int>(charts.size()));
  // Bennis' metric stays under the piece's thresholds except for the one minimum strip.
  const CurveMetricSummary m = summarize_curve_metric(charts[0].figures.curve_metric);
  if (charts[0].figures.i1 - charts[0].figures.i0 + 1 > 2) {
    EXPECT_LE(m.max, 0.01);
  }
  EXPECT_GE(m.max, m.mean);
  EXPECT_GT(m.max, 0.0);  // a sphere is not developable
}

TEST(FlattenJob, WithoutAutomaticCoverOnlyThePickedPiecesAreFlattened) {
  FlattenInput in = sphere_input();
  in.pieces.auto_cover = false;
  FlattenOutput none = run_flatten_job(in, nullptr);
  EXPECT_EQ(assembled_mesh(none.flat).num_faces(), 0);
  EXPECT_TRUE(none.flat.charts.empty());
  add_piece(in.pieces, {Family::U, 4, 0, -1}, {0.02, 0.02});
  add_piece(in.pieces, {Family::U, 20, 0, -1}, {0.0, 0.0});
  const FlattenOutput two = run_flatten_job(in, nullptr);
  ASSERT_EQ(two.flat.charts.size(), 2u);
  auto ni = [&](size_t k) { return two.flat.charts[k].figures.i1 - two.flat.charts[k].figures.i0 + 1; };
  EXPECT_LE(ni(1), 2);  // zero thresholds: the one minimum strip
  EXPECT_GT(ni(0), ni(1));
}

TEST(FlattenJob, RelaxRecordsDispersionPerIterationAndTimesEachPiece) {
  FlattenInput in = sphere_input("relax");
  in.options.relax.max_iterations = 4;
  in.options.relax.variation_threshold = 0;
  in.pieces.auto_cover = false;
  add_piece(in.pieces, {Family::U, 8, 0, -1}, {0.05, 0.05});
  const FlattenOutput out = run_flatten_job(in, nullptr);
  ASSERT_EQ(out.flat.charts.size(), 1u);
  const ChartFigures& s = out.flat.charts[0].figures;
  EXPECT_EQ(s.dispersion.size(), static_cast<size_t>(s.iterations) + 1);
  EXPECT_GE(s.iterations, 1);
  EXPECT_EQ(s.metric, "C(C_i.)");
  EXPECT_EQ(out.flat.charts[0].mesh.num_faces(), assembled_mesh(out.flat).num_faces());
  EXPECT_GT(s.ms, 0.0);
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
  in.options.relax.max_iterations = 0;
  const FlattenOutput a = run_flatten_job(in, nullptr);
  in.options.relax.max_iterations = 3;
  in.options.relax.variation_threshold = 0;
  in.reuse = a.source;
  const FlattenOutput b = run_flatten_job(in, nullptr);
  EXPECT_EQ(b.source, a.source);  // same surface and grid: not sampled again
  const Chart& ca = a.flat.charts.at(0);
  const std::vector<ChartUpload> u = plan_chart_uploads({{ca.id, ca.faces_id, ca.placement}}, b.flat.charts);
  ASSERT_EQ(u.size(), 1u);
  EXPECT_EQ(u[0].kind, ChartUpload::Kind::rewrite_uv);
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

TEST(FlattenJob, MeshUnitsScaleTheFileToMillimetresAndAreReloadedWhenChanged) {
  const std::string path = (std::filesystem::temp_directory_path() / "unfurl_viewer_units_test.stl").string();
  std::ofstream(path) << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 2 0\n"
                         "endloop\nendfacet\nendsolid t\n";
  FlattenInput in;
  in.mesh_path = path;
  const auto mm = load_source(in);
  in.reuse = mm;
  in.mesh_units = LengthUnit::in;
  const auto inch = load_source(in);
  ASSERT_NE(inch, mm);
  EXPECT_EQ(mm->mesh->V(2, 1), 2.0);
  EXPECT_EQ(inch->mesh->V(2, 1), 2 * 25.4);
  EXPECT_EQ(inch->mesh->V(1, 0), 25.4);
  EXPECT_EQ(inch->description, path + " (read in in)");
  in.reuse = inch;
  EXPECT_EQ(load_source(in), inch);
  std::filesystem::remove(path);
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

TEST(FlattenJob, AGridThatWouldNotFitIsRefusedBeforeSamplingWithTheEstimate) {
  ::setenv("UNFURL_MEMORY_AVAILABLE", "8000000000", 1);  // 8 GB
  FlattenInput in;
  in.surface = SurfaceSpec{"cone", {}, 20000, 20000};
  in.method = "geodesic";
  std::string message;
  try {
    run_flatten_job(in, nullptr);
  } catch (const InvalidInput& e) {
    message = e.what();
  }
  ::unsetenv("UNFURL_MEMORY_AVAILABLE");
  EXPECT_NE(message.find("cone on a 20000x20000 grid with geodesic: needs about"), std::string::npos) << message;
  EXPECT_NE(message.find("more than the 8.0 GB available"), std::string::npos) << message;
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
