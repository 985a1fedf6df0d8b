// CAD files in the viewer (issue 16): a STEP file opened as the viewer opens a mesh file is read
// whole, shown with each face's Catmull mapping and flattened face by face or joined, as
// `unfurl flatten` does; a broken file is an error in the status line, not a crash.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <cstdio>
#include <string>
#include <thread>

#include "app_state.h"
#include "core/cad/cad_fixtures.h"  // tests/core/cad
#include "flatten_job.h"
#include "render/osmesa_context.h"

namespace unfurl::viewer {
namespace {

void apply_next(AppState& state) {
  while (!apply_worker_result(state, 1600, 1000)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

std::string split_cylinder_file() {
  const std::string path = ::testing::TempDir() + "/viewer_split_cylinder.step";
  test::write_step(test::split_cylinder(20, 50), path);
  return path;
}

TEST(ViewerCad, AStepFileFlattensFaceByFaceAndJoinedAsTheCommandLineDoes) {
  FlattenInput in;
  in.mesh_path = split_cylinder_file();
  in.cad_grid = {33, 9};
  in.method = "arap";
  const FlattenOutput apart = run_flatten_job(in, nullptr);
  ASSERT_TRUE(apart.source->cad);
  EXPECT_EQ(apart.source->cad->faces.size(), 2u);
  // The left view: each face's own (u,v), 33 x 9 samples a face.
  EXPECT_EQ(apart.source->catmull.num_faces(), 2 * 2 * 32 * 8);
  ASSERT_EQ(apart.flat.charts.size(), 2u);
  EXPECT_EQ(apart.flat.charts[0].figures.name, "face 0");
  EXPECT_EQ(apart.flat.charts[1].figures.name, "face 1");
  EXPECT_TRUE(apart.problems.empty());
  in.join_faces.all = true;
  in.reuse = apart.source;
  const FlattenOutput joined = run_flatten_job(in, nullptr);
  EXPECT_EQ(joined.source, apart.source);  // the same file and grid: read once
  ASSERT_EQ(joined.flat.charts.size(), 1u);
  EXPECT_EQ(joined.flat.charts[0].figures.name, "faces 0+1");
  // One rectangle of the full circumference (64 chords) by the height: its triangles' flat area.
  const Chart& c = joined.flat.charts[0];
  double area = 0;
  for (Eigen::Index t = 0; t < c.mesh.F.rows(); ++t) {
    const Eigen::Vector2d p = c.mesh.UV.row(c.mesh.FUV(t, 0)), q = c.mesh.UV.row(c.mesh.FUV(t, 1)),
                          r = c.mesh.UV.row(c.mesh.FUV(t, 2));
    area += 0.5 * std::abs((q - p).x() * (r - p).y() - (q - p).y() * (r - p).x());
  }
  const double chords = 64 * 2 * 20 * std::sin(std::numbers::pi / 64);
  EXPECT_NEAR(area, chords * 50, 1e-6 * chords * 50);
  EXPECT_TRUE(joined.problems.empty());
}

TEST(ViewerCad, AnOpenedStepFileIsShownAndABrokenOneIsAnErrorLine) {
  render::OsmesaContext gl(64, 64);
  AppState state;
  state.cad_grid = {17, 9};
  open_mesh_file(state, split_cylinder_file());
  apply_next(state);
  ASSERT_TRUE(state.result);
  EXPECT_TRUE(state.error.empty()) << state.error;
  EXPECT_EQ(state.result->flat.num_pieces, 2);  // face by face with the mesh file's default method
  EXPECT_NE(state.result->source->description.find("2 face(s), 2 edge(s) shared"), std::string::npos)
      << state.result->source->description;
  const std::string broken = ::testing::TempDir() + "/viewer_broken.step";
  {
    std::FILE* f = std::fopen(broken.c_str(), "w");
    ASSERT_TRUE(f);
    std::fputs("ISO-10303-21;\nHEADER;\nnonsense\n", f);
    std::fclose(f);
  }
  open_mesh_file(state, broken);
  apply_next(state);
  EXPECT_NE(state.error.find("viewer_broken.step: not a readable STEP file"), std::string::npos) << state.error;
  EXPECT_EQ(state.error.find('\n'), std::string::npos);
}

}  // namespace
}  // namespace unfurl::viewer
