// The piece tools on a mesh file (issue 13, part 8): a picked vertex path grows the first piece with
// its own thresholds, a click sequence draws the curve, and the selected piece's initial curve, its
// parallels and the isolines of a field reach the scene as overlay lines.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "app_state.h"
#include "flatten_job.h"
#include "overlays.h"
#include "render/osmesa_context.h"

namespace unfurl::viewer {
namespace {

// A paraboloid cap z = (x^2 + y^2) / 50 over [-20, 20]^2 mm, n x n quads split in two: doubly curved,
// so a piece's Cr grows away from its initial curve. Vertex (i, j) is row j (n + 1) + i.
std::string write_cap(const std::string& name, int n) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream f(path);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = -20.0 + 40.0 * i / n, y = -20.0 + 40.0 * j / n;
      f << "v " << x << ' ' << y << ' ' << (x * x + y * y) / 50.0 << '\n';
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i + 1, b = a + 1, c = a + n + 2, d = a + n + 1;
      f << "f " << a << ' ' << b << ' ' << c << "\nf " << a << ' ' << c << ' ' << d << '\n';
    }
  return path;
}

std::string middle_row(int n) {
  std::string t = "v:";
  for (int i = 0; i <= n; ++i) t.append(i ? "," : "").append(std::to_string((n / 2) * (n + 1) + i));
  return t;
}

void apply_next(AppState& state) {
  while (!apply_worker_result(state, 800, 600)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

TEST(FlattenJob, APickedMeshCurveGrowsTheFirstPieceUpToItsOwnThresholds) {
  const int n = 16;
  const std::string path = write_cap("unfurl_viewer_cap_job.obj", n);
  FlattenInput in;
  in.mesh_path = path;
  in.method = "geodesic";
  in.pieces.auto_cover = false;
  add_piece(in.pieces, parse_mesh_curve(middle_row(n)), {0.01, 0.01});
  const FlattenOutput tight = run_flatten_job(in, nullptr);
  ASSERT_EQ(tight.flat.charts.size(), 1u);
  const Chart& c = tight.flat.charts[0];
  EXPECT_EQ(describe_chart_curve(c.figures.initial_curve), middle_row(n));
  EXPECT_FALSE(c.figures.automatic);
  EXPECT_TRUE(tight.problems.empty()) << tight.problems.front().text();
  in.pieces.specs[0].grow = GrowOptions{0.1, 0.1};  // the slider
  const FlattenOutput wide = run_flatten_job(in, nullptr);
  ASSERT_EQ(wide.flat.charts.size(), 1u);
  EXPECT_GT(wide.flat.charts[0].mesh.num_faces(), c.mesh.num_faces());
  EXPECT_LT(c.mesh.num_faces(), 2 * n * n);
  // With the automatic cover the rest of the cap is flattened too, the pick first.
  in.pieces.auto_cover = true;
  const FlattenOutput all = run_flatten_job(in, nullptr);
  EXPECT_EQ(describe_chart_curve(all.flat.charts[0].figures.initial_curve), middle_row(n));
  EXPECT_EQ(assembled_mesh(all.flat).num_faces(), 2 * n * n);
  // A picked isoparametric is the pick's error on a mesh, not a projection shown in its place.
  FlattenInput grid_pick = in;
  grid_pick.pieces.specs.clear();
  add_piece(grid_pick.pieces, InitialCurve{InitialCurve::Family::U, 3, 0, -1}, {});
  EXPECT_THROW(run_flatten_job(grid_pick, nullptr), InvalidInput);
  std::filesystem::remove(path);
}

TEST(AppState, ClickedVerticesDrawACurveThatGrowsAPieceWithItsCurveParallelsAndIsolinesShown) {
  render::OsmesaContext gl(64, 64);
  const int n = 16;
  const std::string path = write_cap("unfurl_viewer_cap_state.obj", n);
  AppState state;
  state.use_mesh = true;
  state.mesh_path = path;
  state.method = "geodesic";
  state.pieces.auto_grow = GrowOptions{0.01, 0.01};
  request_flatten(state);  // automatic pieces first: a result to click on
  apply_next(state);
  ASSERT_TRUE(state.result);
  ASSERT_TRUE(state.source_graph);

  const int a = (n / 2) * (n + 1) + 2, b = (n / 2) * (n + 1) + n - 2;  // two vertices of the middle row
  EXPECT_TRUE(click_mesh_vertex(state, a));
  EXPECT_TRUE(click_mesh_vertex(state, b));
  prepare_scene(state);  // the draft: markers and the shortest edge path between them
  ASSERT_TRUE(state.overlays.draft);
  EXPECT_EQ(state.overlays.draft->num_segments(), 3 + 3 + (n - 4));
  EXPECT_TRUE(click_mesh_vertex(state, b));  // the last one again: grows the piece
  EXPECT_TRUE(state.draft.vertices.empty());
  ASSERT_EQ(state.pieces.specs.size(), 1u);
  apply_next(state);
  ASSERT_GE(state.result->flat.charts.size(), 2u) << state.error;  // the pick, then the automatic rest
  EXPECT_FALSE(state.result->flat.charts[0].figures.automatic);
  EXPECT_EQ(state.selected_piece, 0);
  const auto* curve = std::get_if<VertexPath>(&state.result->flat.charts[0].figures.initial_curve);
  ASSERT_NE(curve, nullptr);
  EXPECT_EQ(curve->vertices.size(), static_cast<size_t>(n - 3));  // a .. b along the row

  state.isoline_field = "gauss";
  state.isoline_levels = 6;
  prepare_scene(state);
  EXPECT_TRUE(state.error.empty()) << state.error;
  ASSERT_TRUE(state.overlays.piece_curve);
  EXPECT_EQ(state.overlays.piece_curve->num_segments(), n - 4);
  ASSERT_TRUE(state.overlays.parallels);
  EXPECT_GT(state.overlays.parallel_levels, 0);
  EXPECT_GT(state.overlays.parallel_segments, 2 * state.overlays.parallel_levels);
  ASSERT_TRUE(state.overlays.isolines);
  EXPECT_GT(state.overlays.isoline_segments, 6);
  EXPECT_EQ(state.scene.overlays.size(), 3u);  // isolines, parallels, initial curve

  // The distance from the selected piece's curve: 10 levels, each a closed loop or an arc around it.
  state.isoline_field = kDistanceField;
  state.isoline_levels = 10;
  prepare_scene(state);
  EXPECT_TRUE(state.error.empty()) << state.error;
  EXPECT_GT(state.overlays.isoline_segments, 10 * 2);
  state.selected_piece = -1;
  prepare_scene(state);  // no piece selected: said, not thrown
  EXPECT_NE(state.error.find("select a piece"), std::string::npos) << state.error;
  EXPECT_FALSE(state.overlays.isolines);
  EXPECT_FALSE(state.overlays.parallels);
  std::filesystem::remove(path);
}

TEST(Overlays, AGridPiecesInitialCurveIsItsRowOfGridVertices) {
  FlattenInput in;
  in.surface = SurfaceSpec{"cylinder", {}, 9, 7};
  in.method = "geodesic";
  in.pieces.auto_cover = false;
  add_piece(in.pieces, InitialCurve{InitialCurve::Family::U, 4, 0, -1}, {0.05, 0.05});
  const FlattenOutput out = run_flatten_job(in, nullptr);
  ASSERT_EQ(out.flat.charts.size(), 1u);
  const std::vector<int> v = initial_curve_vertices(out.flat.charts[0]);
  ASSERT_EQ(v.size(), 7u);
  const SampledGrid& g = *out.source->grid;
  for (int j = 0; j < 7; ++j) EXPECT_TRUE(out.flat.source_V.row(v[static_cast<size_t>(j)]).isApprox(g.point(4, j).transpose()));
  // Its distance field is zero on the curve and grows away from it.
  const Eigen::VectorXd d = isoline_values(out, kDistanceField, 0);
  for (int x : v) EXPECT_EQ(d[x], 0.0);
  EXPECT_GT(d.maxCoeff(), 0.0);
  EXPECT_THROW(isoline_values(out, "conformal", 0), InvalidInput);  // a face field
}

}  // namespace
}  // namespace unfurl::viewer
