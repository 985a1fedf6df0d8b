// Golden-image tests: fixed scenes built in code, compared with tests/golden/<name>.png.
// Regenerate with `cmake --build build --target update_goldens` (see golden.h).
#include "golden.h"

#include <gtest/gtest.h>

#include <numbers>

#include "gl_fixture.h"
#include "render/scene.h"
#include "test_meshes.h"

namespace unfurl::render {
namespace {

constexpr double kPi = std::numbers::pi;

void expect_golden(const Image& image, const std::string& name, const test::GoldenTolerance& tol) {
  const test::GoldenResult r = test::compare_to_golden(image, name, tol);
  EXPECT_TRUE(r.passed) << r.message;
  if (r.passed) std::cout << "[ golden   ] " << r.message << "\n";
}

#define SKIP_UNLESS_GOLDEN_RENDERER()                      \
  do {                                                     \
    const std::string reason = test::golden_skip_reason(); \
    if (!reason.empty()) GTEST_SKIP() << reason;           \
  } while (0)

// Tolerances (golden.h): llvmpipe frames are byte-identical run to run (PLATFORM.md); a few levels of
// drift, almost no pixels beyond.
constexpr test::GoldenTolerance kShaded = test::kShadedTolerance;
constexpr test::GoldenTolerance kFlat = test::kFlatTolerance;

TEST(Golden, SphereWithCatmullCheckerAndSeam) {
  test::GlTestContext gl(256, 256);
  SKIP_UNLESS_GOLDEN_RENDERER();
  const MeshBuffers sphere(test::make_uv_sphere(50.0, 48, 24));
  const LineBuffers seam(test::uv_sphere_seam(50.0, 24));
  Scene s;
  s.mode = ViewMode::catmull;
  s.catmull = &sphere;
  s.seams = &seam;
  s.camera = OrbitCamera::framing(sphere.bounds(), 1.0, 0.35, 0.4);
  s.camera.zoom(0.7);  // the box's bounding sphere is larger than the sphere itself
  s.catmull_square = 1.0 / 16.0;
  s.background = {0.97f, 0.97f, 0.97f};
  expect_golden(render_to_image(gl.context, gl.renderer, s), "sphere_catmull_checker", kShaded);
}

TEST(Golden, FlatPatternOfTwoPiecesWithOutlineAndScaleBar) {
  test::GlTestContext gl(256, 192);
  SKIP_UNLESS_GOLDEN_RENDERER();
  const MeshBuffers pieces(test::make_two_pieces(60.0, 80.0, 3, 4, 15.0));
  Scene s;
  s.mode = ViewMode::pattern;
  s.flat = {PlacedMesh{&pieces}};
  s.pattern_camera = PatternCamera::framing(pieces.uv_bounds(), 256.0 / 192.0, 0.08);
  s.texture.square = 10.0;
  s.surface.color_pieces = true;
  expect_golden(render_to_image(gl.context, gl.renderer, s), "pattern_two_pieces", kFlat);
}

TEST(Golden, HeatMapOfHeightOnASphereWithLegend) {
  test::GlTestContext gl(320, 240);
  SKIP_UNLESS_GOLDEN_RENDERER();
  const TriMesh mesh = test::make_uv_sphere(50.0, 32, 16);
  MeshFields fields;
  fields.vertex_scalar = mesh.V.col(2);
  const MeshBuffers sphere(mesh, fields);
  Scene s;
  s.mode = ViewMode::heat;
  s.flat = {PlacedMesh{&sphere}};
  s.camera = OrbitCamera::framing(sphere.bounds(), 320.0 / 240.0, -0.6, 0.3);
  s.camera.target.y += 18.0;  // make room for the legend on the right
  s.heat.location = ScalarLocation::vertex;
  s.heat.colormap = ColormapKind::turbo;
  s.heat.title = "z mm";
  s.surface.wireframe = true;
  s.surface.wire_color = {0.15f, 0.15f, 0.15f};
  expect_golden(render_to_image(gl.context, gl.renderer, s), "heat_sphere_legend", kShaded);
}

TEST(Golden, SplitViewOfACylinderCatmullVersusDeveloped) {
  test::GlTestContext gl(384, 192);
  SKIP_UNLESS_GOLDEN_RENDERER();
  const double radius = 40.0, height = 60.0, angle = 0.75 * kPi;
  const MeshBuffers catmull(test::make_cylinder_patch(radius, height, angle, 24, 6, true));
  const MeshBuffers flat(test::make_cylinder_patch(radius, height, angle, 24, 6, false));
  Scene s;
  s.mode = ViewMode::split;
  s.catmull = &catmull;
  s.flat = {PlacedMesh{&flat}};
  s.camera = OrbitCamera::framing(flat.bounds(), 192.0 / 192.0, 1.2, 0.35);
  s.catmull_square = 1.0 / 8.0;
  s.texture.square = 10.0;
  expect_golden(render_to_image(gl.context, gl.renderer, s), "split_cylinder", kShaded);
}

}  // namespace
}  // namespace unfurl::render
