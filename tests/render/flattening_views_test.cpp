// The scenes of the first seed rendered from real flattenings (core methods, not meshes built for
// the test): golden images of the cone split view (Fig. 9), the hemisphere relaxed vs Catmull
// (Fig. 12-13), the textured shoe last and its pattern (Fig. 14), and pixel-meaning checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <vector>

#include "core/analysis/affine_distortion.h"
#include "core/analysis/scalar_fields.h"
#include "core/flatten/grid/catmull.h"
#include "core/flatten/grid/last_regions.h"
#include "core/flatten/registry.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/cone.h"
#include "gl_fixture.h"
#include "golden.h"
#include "render/colormap.h"
#include "render/field_style.h"
#include "render/scene.h"

namespace unfurl::render {
namespace {

constexpr test::GoldenTolerance kShaded = test::kShadedTolerance;
constexpr test::GoldenTolerance kFlat = test::kFlatTolerance;

#define SKIP_UNLESS_GOLDEN_RENDERER()                      \
  do {                                                     \
    const std::string reason = test::golden_skip_reason(); \
    if (!reason.empty()) GTEST_SKIP() << reason;           \
  } while (0)

void expect_golden(const Image& image, const std::string& name, const test::GoldenTolerance& tol) {
  const test::GoldenResult r = test::compare_to_golden(image, name, tol);
  EXPECT_TRUE(r.passed) << r.message;
  if (r.passed) std::cout << "[ golden   ] " << r.message << "\n";
}

Flattening one_piece(const SampledGrid& g, const std::string& method, RelaxOptions::Relaxation r = {}) {
  FlattenOptions o;
  o.pieces.curves = {{InitialCurve::Family::U, g.nu / 2, 0, -1}};
  o.pieces.auto_cover = false;
  o.pieces.grow = {1e300, 1e300};
  o.relax.relaxation = r;
  return flatten_grid(g, method, o);
}

Image render_split(test::GlTestContext& gl, const TriMesh& catmull, const Flattening& flat, double yaw, double pitch,
                   int w, int h) {
  const MeshBuffers cat(catmull),
      fl(assembled_mesh(flat), {.vertex_scalar = {}, .face_scalar = {}, .piece = flat.piece, .vertex_normal = {}});
  Scene s;
  s.mode = ViewMode::split;
  s.catmull = &cat;
  s.flat = {PlacedMesh{&fl}};
  s.camera = OrbitCamera::framing(fl.bounds(), 0.5 * w / h, yaw, pitch);
  s.texture.square = 10;
  s.catmull_square = 10;
  s.flat_label = flat.method;
  return render_to_image(gl.context, gl.renderer, s);
}

TEST(FlatteningViews, ConeSplitCatmullVersusGeodesic) {
  test::GlTestContext gl(384, 192);
  SKIP_UNLESS_GOLDEN_RENDERER();
  const SampledGrid g = sample_grid(*make_builtin_surface("cone"), 65, 21);
  expect_golden(render_split(gl, assembled_mesh(flatten_catmull(g)), one_piece(g, "geodesic"), -0.9, 0.45, 384, 192),
                "cone_split_geodesic", kShaded);
}

TEST(FlatteningViews, HemisphereRelaxedVersusCatmull) {
  test::GlTestContext gl(384, 192);
  SKIP_UNLESS_GOLDEN_RENDERER();
  const SampledGrid g = sample_grid(*make_builtin_surface("hemisphere"), 33, 33);
  const Flattening f = one_piece(g, "relax", RelaxOptions::Relaxation::Energy);
  expect_golden(render_split(gl, assembled_mesh(flatten_catmull(g)), f, 0.0, 0.3, 384, 192), "hemisphere_split_relaxed",
                kShaded);
}

TEST(FlatteningViews, ShoeLastTexturedAndItsPattern) {
  test::GlTestContext gl(320, 192);
  SKIP_UNLESS_GOLDEN_RENDERER();
  const SampledGrid g = sample_grid(*make_builtin_surface("shoe-last"), 61, 31);
  const Flattening f = flatten_last_regions(g, "geodesic");
  const MeshBuffers fl(assembled_mesh(f),
                       {.vertex_scalar = {}, .face_scalar = {}, .piece = f.piece, .vertex_normal = {}});
  Scene s;
  s.mode = ViewMode::flat;
  s.flat = {PlacedMesh{&fl}};
  s.camera = OrbitCamera::framing(fl.bounds(), 320.0 / 192, -2.1, 0.3);
  s.texture.square = 10;
  expect_golden(render_to_image(gl.context, gl.renderer, s), "shoe_last_textured", kShaded);
  s.mode = ViewMode::pattern;
  s.pattern_camera = PatternCamera::framing(fl.uv_bounds(), 320.0 / 192, 0.05);
  expect_golden(render_to_image(gl.context, gl.renderer, s), "shoe_last_pattern", kFlat);
}

TEST(FlatteningViews, HeatMapOfADevelopableSurfaceIsUniform) {
  // The cone developed by `geodesic` is an isometry up to the chord approximation: d_p/d_q = 1
  // everywhere, so its heat map, on a fixed range, is one colour.
  const int W = 200, H = 200;
  test::GlTestContext gl(W, H);
  const SampledGrid g = sample_grid(*make_builtin_surface("cone"), 65, 21);
  const Flattening f = one_piece(g, "geodesic");
  const TriMesh f_mesh = assembled_mesh(f);
  const AffineDistortion d = affine_distortion(f_mesh);
  Eigen::VectorXd conformal(f_mesh.num_faces());
  for (int t = 0; t < f_mesh.num_faces(); ++t) conformal[t] = d.dp[t] / d.dq[t];
  const MeshBuffers buf(f_mesh, {.vertex_scalar = {}, .face_scalar = conformal, .piece = {}, .vertex_normal = {}});
  Scene s;
  s.mode = ViewMode::heat;
  s.flat = {PlacedMesh{&buf}};
  s.surface.lighting = false;
  s.heat.auto_range = false;
  s.heat.min = 1.0;
  s.heat.max = 2.0;
  s.heat.legend = false;
  s.camera = OrbitCamera::framing(buf.bounds(), 1.0, -0.9, 0.45);
  const Image img = render_to_image(gl.context, gl.renderer, s);
  const Rgba8 expected = test::to_rgba8(colormap_color(ColormapKind::viridis, 0.0));
  int object = 0, off = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const Rgba8 p = img.at(x, y);
      if (p[0] > 250 && p[1] > 250 && p[2] > 250) continue;  // background
      ++object;
      off += test::rgb_distance(p, expected) > 24;  // antialiased silhouette pixels blend with white
    }
  ASSERT_GT(object, 2000);
  EXPECT_LT(double(off) / object, 0.08) << off << " of " << object << " object pixels off the colour of d_p/d_q = 1";
}

// A core field of Catmull's flattening of a built-in surface as a heat map with its legend, styled as
// the command line and the viewer style it (apply_field_style).
Image render_field(test::GlTestContext& gl, const std::string& surface, const std::string& field, double yaw,
                   double pitch, FieldRange* range = nullptr) {
  const SurfacePtr x = make_builtin_surface(surface);
  const SampledGrid g = sample_grid(*x, 49, 25);
  const Flattening f = flatten_catmull(g);
  const FieldInfo& info = find_field(field);
  const Eigen::VectorXd v = compute_field(field, FieldSource{&f, &g, x.get()});
  MeshFields fields;
  (info.location == FieldLocation::vertex ? fields.vertex_scalar : fields.face_scalar) = v;
  const MeshBuffers buf(assembled_mesh(f), fields);
  Scene s;
  s.mode = ViewMode::heat;
  s.flat = {PlacedMesh{&buf}};
  s.heat.location = info.location == FieldLocation::vertex ? ScalarLocation::vertex : ScalarLocation::face;
  apply_field_style(info, s.heat);
  s.camera = OrbitCamera::framing(buf.bounds(), 320.0 / 240.0, yaw, pitch);
  s.camera.target.y += 0.15 * buf.bounds().sizes().maxCoeff();  // room for the legend on the right
  if (range) *range = heat_range(s.flat, s.heat);
  return render_to_image(gl.context, gl.renderer, s);
}

// Catmull's conformal distortion of the sphere grows without bound towards the poles; the robust
// range leaves the poles out (clipped, and the legend says so), so the rest shows its gradient.
TEST(FlatteningViews, CatmullConformalHeatOfTheSphereShowsItsGradient) {
  test::GlTestContext gl(320, 240);
  SKIP_UNLESS_GOLDEN_RENDERER();
  FieldRange r;
  const Image img = render_field(gl, "sphere", "conformal", -0.6, 0.5, &r);
  EXPECT_DOUBLE_EQ(r.min, 1.0);  // the physical minimum
  EXPECT_GT(r.above, 0.0);
  EXPECT_LT(r.above, 0.1);
  EXPECT_LT(r.max, 3.0);
  expect_golden(img, "sphere_catmull_conformal_heat", kShaded);
}

// point_class of the torus: elliptic outside, hyperbolic inside, parabolic on the two circles
// between, with a discrete legend of one swatch per class.
TEST(FlatteningViews, PointClassOfTheTorusHasADiscreteLegend) {
  test::GlTestContext gl(320, 240);
  SKIP_UNLESS_GOLDEN_RENDERER();
  expect_golden(render_field(gl, "torus", "point_class", -0.6, 0.7), "torus_point_class", kShaded);
}

// Dark/light transitions of the checker along image row y, inside the object (non-background).
int checker_transitions(const Image& img, int y, int x0, int x1) {
  int count = 0, prev = -1;
  for (int x = x0; x < x1; ++x) {
    const Rgba8 p = img.at(x, y);
    const int lum = (p[0] + p[1] + p[2]) / 3;
    if (p[0] > 250 && p[1] > 250 && p[2] > 250) continue;  // background
    const int cls = lum > 128 ? 1 : 0;
    if (prev >= 0 && cls != prev) ++count;
    prev = cls;
  }
  return count;
}

TEST(FlatteningViews, DevelopedConeKeepsCheckerSizeWhileCatmullShrinksItTowardsTheTip) {
  // Seen from the side, each image row crosses one circle of the cone. With the development (an
  // isometry) the number of squares across a circle grows with its radius; with Catmull's mapping
  // every circle holds the same number of squares, so they shrink towards the tip.
  const int W = 480, H = 480;
  test::GlTestContext gl(W, H);
  const ConeParams cp{100, 30, 0.35, 360};
  const SampledGrid g = sample_grid(*make_cone(cp), 129, 33);
  const Flattening dev = one_piece(g, "geodesic");
  const TriMesh cat = assembled_mesh(flatten_catmull(g));
  auto transitions_at = [&](const TriMesh& m, double& ratio) {
    const MeshBuffers buf(m);
    Scene s;
    s.mode = ViewMode::flat;
    s.flat = {PlacedMesh{&buf}};
    s.surface.lighting = false;
    s.seams = nullptr;
    s.camera = OrbitCamera::framing(buf.bounds(), 1.0, -1.3, 0.0);
    s.texture.square = 4;
    const Image img = render_to_image(gl.context, gl.renderer, s);
    // Rows a tenth of the cone's image height below its top and above its bottom.
    int top = H, bottom = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const Rgba8 p = img.at(x, y);
        if (!(p[0] > 250 && p[1] > 250 && p[2] > 250)) {
          top = std::min(top, y);
          bottom = std::max(bottom, y);
        }
      }
    const int h = bottom - top;
    const int n_tip = checker_transitions(img, top + h / 10, 0, W);
    const int n_base = checker_transitions(img, bottom - h / 10, 0, W);
    ratio = double(n_tip) / n_base;
    return n_base;
  };
  double r_dev = 0, r_cat = 0;
  ASSERT_GT(transitions_at(assembled_mesh(dev), r_dev), 10);
  ASSERT_GT(transitions_at(cat, r_cat), 10);
  // Radii of the two circles crossed: the cone's radius is linear in height.
  const double t_tip = cp.apex_cut + 0.1 * (1 - cp.apex_cut), t_base = 1 - 0.1 * (1 - cp.apex_cut);
  const double radius_ratio = t_tip / t_base;
  EXPECT_NEAR(r_dev, radius_ratio, 0.25 * radius_ratio) << "developed: squares keep their size";
  EXPECT_NEAR(r_cat, 1.0, 0.25) << "Catmull: the same number of squares on every circle";
}

}  // namespace
}  // namespace unfurl::render
