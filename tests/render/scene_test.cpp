// Pixel-meaning tests of render_scene: known scenes, drawn offscreen, read back and measured.
#include "render/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/error.h"
#include "gl_fixture.h"
#include "test_meshes.h"

namespace unfurl::render {
namespace {

using test::GlTestContext;
using test::make_plane;
using test::rgb_distance;
using test::to_rgba8;

constexpr double kPi = std::numbers::pi;

// Lengths of runs of equal class along row y between x0 and x1, class = classify(pixel).
template <class Classify>
std::vector<std::pair<int, int>> runs(const Image& image, int y, int x0, int x1, Classify classify) {
  std::vector<std::pair<int, int>> out;  // (class, length)
  for (int x = x0; x < x1; ++x) {
    const int c = classify(image.at(x, y));
    if (out.empty() || out.back().first != c) {
      out.push_back({c, 1});
    } else {
      ++out.back().second;
    }
  }
  return out;
}

int dark_light(const Rgba8& p) { return p[0] < 128 ? 1 : 0; }

// A scene looking straight down at a 100 x 100 mm plane, plain shading, black-and-white checker.
Scene top_view_scene(const MeshBuffers& mesh, double visible_mm) {
  Scene s;
  s.mode = ViewMode::flat;
  s.flat = {PlacedMesh{&mesh}};
  s.camera.target = {50, 50, 0};
  s.camera.yaw = -kPi / 2;
  s.camera.pitch = kPi / 2;
  s.camera.distance = visible_mm / (2.0 * std::tan(0.5 * s.camera.fov_y));
  s.camera.scene_radius = 75;
  s.surface.lighting = false;
  s.texture.color_a = {1, 1, 1};
  s.texture.color_b = {0, 0, 0};
  s.texture.square = 10.0;
  s.background = {0.5f, 0.5f, 0.5f};
  return s;
}

Scene pattern_scene(const MeshBuffers& mesh) {
  Scene s;
  s.mode = ViewMode::pattern;
  s.flat = {PlacedMesh{&mesh}};
  s.pattern_camera.center = {50, 50};
  s.pattern_camera.height = 100;
  s.pattern_outline = false;
  s.scale_bar = false;
  s.texture.color_a = {1, 1, 1};
  s.texture.color_b = {0, 0, 0};
  s.texture.square = 10.0;
  return s;
}

TEST(RenderScene, PatternCheckerOfTenMillimetresShowsTenSquaresAcrossAHundredMillimetres) {
  GlTestContext gl(200, 200);
  const MeshBuffers mesh(make_plane(100, 100, 4, 4));
  const Image image = render_to_image(gl.context, gl.renderer, pattern_scene(mesh));
  for (int y : {5, 55, 101, 187}) {
    const auto r = runs(image, y, 0, 200, dark_light);
    ASSERT_EQ(r.size(), 10u) << "row " << y;
    for (const auto& [cls, len] : r) EXPECT_NEAR(len, 20, 1) << "row " << y;  // 10 mm = 20 px
  }
  // The square at UV [0, 10)^2 (bottom left) is color_a; its right and upper neighbours are color_b.
  EXPECT_EQ(rgb_distance(image.at(10, 190), {255, 255, 255, 255}), 0);
  EXPECT_EQ(rgb_distance(image.at(30, 190), {0, 0, 0, 255}), 0);
  EXPECT_EQ(rgb_distance(image.at(10, 170), {0, 0, 0, 255}), 0);
}

TEST(RenderScene, StripesRunAcrossUAndGridLinesSitOnMultiplesOfTheSpacing) {
  GlTestContext gl(200, 200, 0);
  const MeshBuffers mesh(make_plane(100, 100, 2, 2));
  Scene s = pattern_scene(mesh);
  s.texture.kind = TextureKind::stripes;  // bands 10 mm wide across u, constant along v
  const Image stripes = render_to_image(gl.context, gl.renderer, s);
  const auto across = runs(stripes, 100, 0, 200, dark_light);
  ASSERT_EQ(across.size(), 10u);
  for (const auto& [cls, len] : across) EXPECT_EQ(len, 20);
  for (int x : {10, 30, 150}) {
    for (int y = 0; y < 200; y += 13) EXPECT_EQ(stripes.at(x, y), stripes.at(x, 0)) << x << "," << y;
  }

  s.texture.kind = TextureKind::grid;  // 1 mm lines every 10 mm: two pixels at 0.5 mm per pixel
  s.texture.grid_line = 0.1f;
  const Image grid = render_to_image(gl.context, gl.renderer, s);
  for (int k = 1; k < 10; ++k) {
    const int x = 20 * k;  // u = 10 k mm lies between pixels x - 1 and x
    EXPECT_LT(grid.at(x - 1, 110)[0], 30) << k;
    EXPECT_LT(grid.at(x, 110)[0], 30) << k;
    EXPECT_GT(grid.at(x - 3, 110)[0], 225) << k;
    EXPECT_GT(grid.at(x + 2, 110)[0], 225) << k;
    EXPECT_LT(grid.at(110, x)[0], 30) << k;  // and the lines of constant v
  }
}

TEST(RenderScene, CheckerEdgesAreAntialiasedNotAliased) {
  GlTestContext gl(200, 200, 0);  // no MSAA: the grey comes from the shader's analytic filter alone
  const MeshBuffers mesh(make_plane(100, 100, 1, 1));
  Scene s = pattern_scene(mesh);
  s.pattern_camera.center = {50.25, 50.25};  // square edges fall on pixel centres (0.5 mm per pixel)
  const Image image = render_to_image(gl.context, gl.renderer, s);
  int grey = 0;
  for (int x = 0; x < 200; ++x) {
    const int v = image.at(x, 95)[0];  // row 95 is inside a row of squares
    if (v > 40 && v < 215) ++grey;
  }
  EXPECT_GE(grey, 9);                        // a half-covered pixel, filtered to grey, at each of the 9 edges crossed
  EXPECT_LE(grey, 10);                       // and no blur beyond the pixel footprint
  EXPECT_NEAR(image.at(19, 95)[0], 128, 8);  // the edge u = 10 mm sits on pixel 19's centre
  // A checker far smaller than a pixel averages to the mid colour instead of moiré.
  s.texture.square = 0.01;
  const Image fine = render_to_image(gl.context, gl.renderer, s);
  for (int x = 20; x < 180; x += 7) EXPECT_NEAR(fine.at(x, 100)[0], 128, 12) << x;
}

TEST(RenderScene, PerspectiveTopViewShowsTheSameTenSquares) {
  GlTestContext gl(200, 200);
  const MeshBuffers mesh(make_plane(100, 100, 4, 4));
  const Image image = render_to_image(gl.context, gl.renderer, top_view_scene(mesh, 125.0));
  const auto cls = [](const Rgba8& p) { return p[0] < 60 ? 1 : (p[0] > 200 ? 2 : 0); };
  const auto r = runs(image, 100, 0, 200, cls);
  // background, 10 alternating squares, background; each square 100/125 * 200 / 10 = 16 px.
  ASSERT_EQ(r.size(), 12u);
  EXPECT_EQ(r.front().first, 0);
  EXPECT_EQ(r.back().first, 0);
  EXPECT_NEAR(r.front().second, 20, 1);
  for (std::size_t i = 1; i + 1 < r.size(); ++i) EXPECT_NEAR(r[i].second, 16, 1) << i;
}

TEST(RenderScene, HighlightSegmentsAreDrawnOverTheSurfaceInTheHighlightColour) {
  GlTestContext gl(200, 200);
  const MeshBuffers mesh(make_plane(100, 100, 4, 4));
  const LineBuffers line({Segment3{Eigen::Vector3d(50, 0, 0), Eigen::Vector3d(50, 100, 0)}});
  Scene s = top_view_scene(mesh, 125.0);
  s.texture.kind = TextureKind::plain;
  const Image plain = render_to_image(gl.context, gl.renderer, s);
  s.highlight = &line;
  s.lines.highlight_color = {1.0f, 0.0f, 0.0f};
  s.lines.highlight_width = 5.0f;
  const Image lit = render_to_image(gl.context, gl.renderer, s);
  const Rgba8 red = to_rgba8(s.lines.highlight_color);
  const Rgba8 white = to_rgba8(s.texture.color_a);
  // x = 50 mm is the middle column; the line is 5 px wide there and absent 20 px to the side.
  EXPECT_LE(rgb_distance(plain.at(100, 100), white), 2);
  EXPECT_LE(rgb_distance(lit.at(100, 100), red), 8);
  EXPECT_LE(rgb_distance(lit.at(99, 60), red), 8);
  EXPECT_LE(rgb_distance(lit.at(120, 100), white), 2);
}

TEST(RenderScene, BackgroundWhereNothingIsDrawn) {
  GlTestContext gl(120, 80);
  const MeshBuffers mesh(make_plane(100, 100, 2, 2));
  Scene s = top_view_scene(mesh, 400.0);  // the plane covers the middle only
  s.background = {0.2f, 0.4f, 0.6f};
  const Image image = render_to_image(gl.context, gl.renderer, s);
  const Rgba8 bg = to_rgba8(s.background);
  for (int x : {0, 119}) {
    for (int y : {0, 79}) EXPECT_EQ(image.at(x, y), bg) << x << "," << y;
  }
  EXPECT_NE(image.at(60, 40), bg);
}

TEST(RenderScene, ConstantHeatFieldIsUniformAndMatchesTheColourMap) {
  GlTestContext gl(160, 160);
  TriMesh plane = make_plane(100, 100, 6, 6);
  MeshFields fields;
  fields.face_scalar = Eigen::VectorXd::Constant(plane.num_faces(), 0.25);
  const MeshBuffers mesh(plane, fields);
  Scene s = top_view_scene(mesh, 125.0);
  s.mode = ViewMode::heat;
  s.heat.auto_range = false;
  s.heat.min = 0.0;
  s.heat.max = 1.0;
  s.heat.legend = false;
  const Image image = render_to_image(gl.context, gl.renderer, s);
  const Rgba8 expected = to_rgba8(colormap_color(ColormapKind::viridis, 0.25));
  // The plane spans 128 px in the middle: every pixel inside it has the same colour.
  const Rgba8 first = image.at(20, 20);
  EXPECT_LE(rgb_distance(first, expected), 2);
  for (int y = 18; y < 142; ++y) {
    for (int x = 18; x < 142; ++x) ASSERT_EQ(image.at(x, y), first) << x << "," << y;
  }
}

TEST(RenderScene, FaceScalarsColourEachFaceAndVertexScalarsInterpolate) {
  GlTestContext gl(200, 200);
  TriMesh plane = make_plane(100, 100, 2, 1);
  MeshFields fields;
  fields.face_scalar.resize(plane.num_faces());
  for (int f = 0; f < plane.num_faces(); ++f) fields.face_scalar[f] = plane.V(plane.F(f, 0), 0) < 25 ? 0.0 : 1.0;
  fields.vertex_scalar = plane.V.col(0) / 100.0;
  const MeshBuffers mesh(plane, fields);
  Scene s = pattern_scene(mesh);
  s.pattern_heat = true;
  s.heat.legend = false;
  s.heat.colormap = ColormapKind::turbo;
  const Image faces = render_to_image(gl.context, gl.renderer, s);
  EXPECT_LE(rgb_distance(faces.at(50, 100), to_rgba8(colormap_color(ColormapKind::turbo, 0.0))), 2);
  EXPECT_LE(rgb_distance(faces.at(150, 100), to_rgba8(colormap_color(ColormapKind::turbo, 1.0))), 2);

  s.heat.location = ScalarLocation::vertex;
  const Image vertices = render_to_image(gl.context, gl.renderer, s);
  for (int x : {10, 50, 90, 130, 170}) {
    const double t = (x + 0.5) / 200.0;  // pixel centre, u / 100 mm
    EXPECT_LE(rgb_distance(vertices.at(x, 100), to_rgba8(colormap_color(ColormapKind::turbo, t))), 3) << x;
  }
}

TEST(RenderScene, AutoRangeSpansTheFieldAndCenterZeroMakesItSymmetric) {
  GlTestContext gl(8, 8);
  TriMesh plane = make_plane(10, 10, 2, 2);
  MeshFields fields;
  fields.vertex_scalar = Eigen::VectorXd::LinSpaced(plane.num_vertices(), -1.0, 3.0);
  fields.vertex_scalar[4] = std::numeric_limits<double>::quiet_NaN();
  const MeshBuffers mesh(plane, fields);
  HeatStyle h;
  h.location = ScalarLocation::vertex;
  FieldRange r = heat_range(mesh, h);
  EXPECT_DOUBLE_EQ(r.min, -1.0);
  EXPECT_DOUBLE_EQ(r.max, 3.0);
  EXPECT_EQ(r.above, 0.0);
  h.rule.symmetric = true;
  r = heat_range(mesh, h);
  EXPECT_DOUBLE_EQ(r.min, -3.0);
  EXPECT_DOUBLE_EQ(r.max, 3.0);
  h.location = ScalarLocation::face;
  EXPECT_THROW(heat_range(mesh, h), InvalidInput);  // no face field
  h.location = ScalarLocation::vertex;
  h.auto_range = false;
  h.min = 2;
  h.max = 2;
  EXPECT_THROW(heat_range(mesh, h), InvalidInput);
}

TEST(RenderScene, PiecesAreColouredByTheirId) {
  GlTestContext gl(200, 100);
  const MeshBuffers mesh(test::make_two_pieces(50, 50, 2, 2, 0.0));
  EXPECT_EQ(mesh.num_pieces(), 2);
  Scene s = pattern_scene(mesh);
  s.pattern_camera.height = 50;
  s.pattern_camera.center = {50, 25};
  s.texture.kind = TextureKind::plain;
  s.surface.color_pieces = true;
  const Image image = render_to_image(gl.context, gl.renderer, s);
  EXPECT_LE(rgb_distance(image.at(50, 50), to_rgba8({0.894f, 0.102f, 0.110f})), 2);   // piece 0
  EXPECT_LE(rgb_distance(image.at(150, 50), to_rgba8({0.216f, 0.494f, 0.722f})), 2);  // piece 1
}

TEST(RenderScene, WireframeDarkensTriangleEdgesOnly) {
  GlTestContext gl(200, 200);
  const MeshBuffers mesh(make_plane(100, 100, 1, 1));  // two triangles split along the diagonal
  Scene s = pattern_scene(mesh);
  s.texture.kind = TextureKind::plain;
  s.surface.wireframe = true;
  s.surface.wire_width = 1.5f;
  s.surface.wire_color = {0, 0, 0};
  const Image image = render_to_image(gl.context, gl.renderer, s);
  // The diagonal from UV (0, 0) (bottom left) to (100, 100) (top right) is dark along its length.
  for (int i = 20; i < 180; i += 10) EXPECT_LT(image.at(i, 199 - i)[0], 110) << i;
  // Away from edges the surface keeps its colour.
  EXPECT_EQ(rgb_distance(image.at(150, 100), {255, 255, 255, 255}), 0);
  EXPECT_EQ(rgb_distance(image.at(50, 100), {255, 255, 255, 255}), 0);
}

TEST(RenderScene, SeamsAreDrawnOverTheSurface) {
  GlTestContext gl(200, 200);
  const MeshBuffers mesh(make_plane(100, 100, 2, 2));
  const LineBuffers seam({{Eigen::Vector3d(0, 50, 0), Eigen::Vector3d(100, 50, 0)}});
  Scene s = top_view_scene(mesh, 125.0);
  s.texture.kind = TextureKind::plain;
  s.seams = &seam;
  s.lines.seam_width = 3.0f;
  s.lines.seam_color = {1, 0, 0};
  const Image image = render_to_image(gl.context, gl.renderer, s);
  // y = 50 mm is the middle row; the plane spans x in [36, 164).
  for (int x = 40; x < 160; x += 15) EXPECT_LE(rgb_distance(image.at(x, 100), {255, 0, 0, 255}), 30) << x;
  EXPECT_EQ(image.at(100, 90), (Rgba8{255, 255, 255, 255}));
}

TEST(RenderScene, SplitViewDrawsCatmullLeftAndFlattenedRight) {
  GlTestContext gl(400, 200);
  TriMesh flat = make_plane(100, 100, 4, 4);
  TriMesh catmull = flat;
  catmull.UV /= 100.0;  // parameter units
  const MeshBuffers flat_mesh(flat), catmull_mesh(catmull);
  Scene s = top_view_scene(flat_mesh, 125.0);
  s.mode = ViewMode::split;
  s.catmull = &catmull_mesh;
  s.catmull_square = 0.05;  // 20 squares across the parameter square
  s.labels = false;
  const Image image = render_to_image(gl.context, gl.renderer, s);
  const auto bw = [](const Rgba8& p) { return p[0] < 60 ? 1 : (p[0] > 200 ? 2 : 0); };
  const auto left = runs(image, 101, 0, 199, bw);
  const auto right = runs(image, 101, 201, 400, bw);
  EXPECT_EQ(left.size(), 22u);   // background + 20 squares + background
  EXPECT_EQ(right.size(), 12u);  // background + 10 squares + background
  // The divider between the halves is drawn in the HUD ink colour (light on this mid-grey background).
  EXPECT_GT(rgb_distance(image.at(199, 5), to_rgba8(s.background)), 60);
  EXPECT_EQ(image.at(197, 5), to_rgba8(s.background));
}

TEST(RenderScene, MultisamplingBlendsTriangleEdges) {
  auto edge_levels = [](int samples) {
    GlTestContext gl(100, 100, samples);
    TriMesh tri;
    tri.V.resize(3, 3);
    tri.V << 10, 5, 0, 90, 30, 0, 30, 95, 0;
    tri.F.resize(1, 3);
    tri.F << 0, 1, 2;
    const MeshBuffers mesh(tri);
    Scene s;
    s.mode = ViewMode::flat;  // the triangle has no UVs: a plain top view
    s.flat = {PlacedMesh{&mesh}};
    s.camera.target = {50, 50, 0};
    s.camera.yaw = -kPi / 2;
    s.camera.pitch = kPi / 2;
    s.camera.distance = 100 / (2.0 * std::tan(0.5 * s.camera.fov_y));
    s.camera.scene_radius = 75;
    s.surface.lighting = false;
    s.texture.kind = TextureKind::plain;
    s.texture.color_a = {0, 0, 0};
    const Image image = render_to_image(gl.context, gl.renderer, s);
    int partial = 0;
    for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
      if (image.rgba[i] != 0 && image.rgba[i] != 255) ++partial;
    }
    return std::make_pair(gl.renderer.msaa_samples(), partial);
  };
  const auto [off_samples, off_partial] = edge_levels(0);
  const auto [on_samples, on_partial] = edge_levels(4);
  EXPECT_EQ(off_samples, 0);
  EXPECT_EQ(off_partial, 0);
  ASSERT_GT(on_samples, 1) << "llvmpipe offers multisampling (GL_MAX_SAMPLES = 4)";
  EXPECT_GT(on_partial, 100);  // the three edges are blended
}

TEST(RenderScene, ScaleBarHasANiceLengthInMillimetres) {
  GlTestContext gl(200, 200, 0);
  const MeshBuffers mesh(make_plane(100, 100, 1, 1));
  Scene s = pattern_scene(mesh);
  s.texture.kind = TextureKind::plain;
  s.background = {1, 1, 1};
  s.pattern_camera.center = {50, 150};  // the pattern is off screen: only the HUD is drawn
  s.scale_bar = true;
  const Image image = render_to_image(gl.context, gl.renderer, s);
  // 0.5 mm per pixel: a quarter of the width is 25 mm, so the bar is 20 mm = 40 px, at the bottom left.
  int longest = 0;
  for (int y = 150; y < 200; ++y) {
    const auto r = runs(image, y, 0, 200, dark_light);
    for (const auto& [cls, len] : r)
      if (cls == 1) longest = std::max(longest, len);
  }
  EXPECT_EQ(longest, 40);
  HudBatch batch;
  EXPECT_DOUBLE_EQ(add_scale_bar(batch, 0.5, 200, 200, {0, 0, 0}), 20.0);
}

TEST(RenderScene, HeatViewDrawsALegendWithBothEndsOfTheMap) {
  GlTestContext gl(320, 240);
  TriMesh plane = make_plane(100, 100, 4, 4);
  MeshFields fields;
  fields.vertex_scalar = plane.V.col(1) / 100.0;
  const MeshBuffers mesh(plane, fields);
  Scene s = top_view_scene(mesh, 300.0);  // small in the middle, leaving room for the legend
  s.camera.target = {120, 50, 0};         // push the plane to the left
  s.mode = ViewMode::heat;
  s.heat.location = ScalarLocation::vertex;
  s.heat.title = "v";
  s.background = {1, 1, 1};
  const Image image = render_to_image(gl.context, gl.renderer, s);
  const Rgba8 low = to_rgba8(colormap_color(ColormapKind::viridis, 0.0));
  const Rgba8 high = to_rgba8(colormap_color(ColormapKind::viridis, 1.0));
  bool saw_low = false, saw_high = false;
  int ink = 0;
  for (int y = 0; y < 240; ++y) {
    for (int x = 240; x < 320; ++x) {
      saw_low |= rgb_distance(image.at(x, y), low) <= 6;
      saw_high |= rgb_distance(image.at(x, y), high) <= 6;
      ink += image.at(x, y)[0] < 60 && image.at(x, y)[1] < 60;
    }
  }
  EXPECT_TRUE(saw_low);
  EXPECT_TRUE(saw_high);
  EXPECT_GT(ink, 60);  // numbers, title and frame
}

TEST(RenderScene, MissingMeshOrFieldIsInvalidInput) {
  GlTestContext gl(16, 16);
  const MeshBuffers mesh(make_plane(10, 10, 1, 1));
  Scene s;
  s.mode = ViewMode::catmull;
  EXPECT_THROW(render_scene(gl.renderer, s, gl.context.target()), InvalidInput);
  s.mode = ViewMode::heat;
  s.flat = {PlacedMesh{&mesh}};
  EXPECT_THROW(render_scene(gl.renderer, s, gl.context.target()), InvalidInput);  // no scalar field
  s.mode = ViewMode::flat;
  s.texture.kind = TextureKind::image;
  EXPECT_THROW(render_scene(gl.renderer, s, gl.context.target()), InvalidInput);  // no image
}

}  // namespace
}  // namespace unfurl::render
