#include "render/camera.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>
#include <numbers>

#include "core/error.h"
#include "render/glm_eigen.h"

namespace unfurl::render {
namespace {

constexpr double kPi = std::numbers::pi;

glm::dvec3 project(const glm::mat4& view_projection, const glm::dvec3& p) {
  const glm::vec4 clip = view_projection * glm::vec4(glm::vec3(p), 1.0f);
  return glm::dvec3(glm::vec3(clip) / clip.w);
}

// |a - b| <= tol * min(|a|, |b|) (Frobenius norm for matrices), as Eigen's isApprox.
bool is_approx(const glm::dvec3& a, const glm::dvec3& b, double tol) {
  return glm::length(a - b) <= tol * std::min(glm::length(a), glm::length(b));
}
bool is_approx(const glm::dmat3& a, const glm::dmat3& b, double tol) {
  double d = 0, na = 0, nb = 0;
  for (int c = 0; c < 3; ++c) {
    d += glm::dot(a[c] - b[c], a[c] - b[c]);
    na += glm::dot(a[c], a[c]);
    nb += glm::dot(b[c], b[c]);
  }
  return d <= tol * tol * std::min(na, nb);
}

TEST(OrbitCamera, FramingCentersTheBoxAndKeepsItsCornersInView) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-10, 0, 5), Eigen::Vector3d(30, 20, 45));
  for (double aspect : {0.5, 1.0, 2.0}) {
    const OrbitCamera cam = OrbitCamera::framing(box, aspect, 0.3, 0.7);
    const glm::mat4 vp = cam.projection_matrix(aspect) * cam.view_matrix();
    EXPECT_LT(glm::length(glm::dvec2(project(vp, to_glm(Eigen::Vector3d(box.center()))))), 1e-5);
    for (int i = 0; i < 8; ++i) {
      const glm::dvec3 ndc = project(vp, to_glm(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i))));
      EXPECT_LE(std::abs(ndc.x), 1.0) << "aspect " << aspect << " corner " << i;
      EXPECT_LE(std::abs(ndc.y), 1.0) << "aspect " << aspect << " corner " << i;
      EXPECT_GT(ndc.z, -1.0);
      EXPECT_LT(ndc.z, 1.0);
    }
  }
}

TEST(OrbitCamera, TopViewLooksDownZWithXRightAndYUp) {
  OrbitCamera cam;
  cam.yaw = -kPi / 2;
  cam.pitch = kPi / 2;
  cam.distance = 10;
  EXPECT_TRUE(is_approx(cam.eye(), glm::dvec3(0, 0, 10), 1e-12));
  EXPECT_TRUE(is_approx(cam.right(), glm::dvec3(1, 0, 0), 1e-12));
  EXPECT_TRUE(is_approx(cam.up(), glm::dvec3(0, 1, 0), 1e-12));
  const glm::mat4 vp = cam.projection_matrix(1.0) * cam.view_matrix();
  EXPECT_GT(project(vp, {1, 0, 0}).x, 0.0);
  EXPECT_GT(project(vp, {0, 1, 0}).y, 0.0);
}

TEST(OrbitCamera, ViewMatrixIsARigidMotionTakingTheEyeToTheOrigin) {
  OrbitCamera cam;
  cam.target = {1, 2, 3};
  cam.distance = 7;
  cam.yaw = 0.4;
  cam.pitch = -0.3;
  const glm::dmat4 v(cam.view_matrix());
  const glm::dmat3 r(v);
  EXPECT_TRUE(is_approx(r * glm::transpose(r), glm::dmat3(1.0), 1e-6));
  EXPECT_NEAR(glm::determinant(r), 1.0, 1e-6);
  const glm::dvec4 eye = v * glm::dvec4(cam.eye(), 1.0);
  EXPECT_LT(glm::length(glm::dvec3(eye)), 1e-4);
  const glm::dvec4 target = v * glm::dvec4(cam.target, 1.0);
  EXPECT_NEAR(target.z, -7.0, 1e-4);  // in front, looking down -z
}

TEST(OrbitCamera, OrbitClampsPitchAndPanFollowsTheCursor) {
  OrbitCamera cam;
  cam.orbit(0.0, 10.0);
  EXPECT_DOUBLE_EQ(cam.pitch, kPi / 2);
  cam.orbit(0.0, -20.0);
  EXPECT_DOUBLE_EQ(cam.pitch, -kPi / 2);

  // A point on the target plane moves by as many pixels as the cursor.
  OrbitCamera c2;
  c2.distance = 50;
  const double height = 400;
  const glm::dvec3 p = c2.target;
  const glm::mat4 before = c2.projection_matrix(1.0) * c2.view_matrix();
  c2.pan(40, 0, height);
  const glm::mat4 after = c2.projection_matrix(1.0) * c2.view_matrix();
  const double moved_px = (project(after, p).x - project(before, p).x) * 0.5 * height;
  EXPECT_NEAR(moved_px, 40.0, 1e-3);

  c2.zoom(0.5);
  EXPECT_DOUBLE_EQ(c2.distance, 25.0);
}

TEST(OrbitCamera, FramingRejectsAnEmptyBoxOrBadAspect) {
  EXPECT_THROW(OrbitCamera::framing(Eigen::AlignedBox3d(), 1.0), InvalidInput);
  EXPECT_THROW(OrbitCamera::framing(Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()), 0.0),
               InvalidInput);
}

TEST(PatternCamera, FramingMapsTheBoxIntoClipSpaceWithTheMargin) {
  const Eigen::AlignedBox2d box(Eigen::Vector2d(0, 0), Eigen::Vector2d(200, 100));
  const PatternCamera cam = PatternCamera::framing(box, 1.0, 0.0);
  EXPECT_DOUBLE_EQ(cam.height, 200.0);  // width-limited at aspect 1
  const glm::mat4 m = cam.matrix(1.0);
  EXPECT_TRUE(is_approx(project(m, {0, 50, 0}), glm::dvec3(-1, 0, 0), 1e-6));
  EXPECT_TRUE(is_approx(project(m, {200, 100, 0}), glm::dvec3(1, 0.5, 0), 1e-6));
  const PatternCamera wide = PatternCamera::framing(box, 2.0, 0.1);
  EXPECT_DOUBLE_EQ(wide.height, 120.0);  // height-limited at aspect 2, 10% margin each side
  EXPECT_DOUBLE_EQ(wide.mm_per_pixel(240.0), 0.5);
}

// Pixel position (x right, y down from the top) of UV point p in a width x height view.
glm::dvec2 to_pixels(const PatternCamera& cam, const glm::dvec2& p, int width, int height) {
  const glm::dvec3 ndc = project(cam.matrix(static_cast<double>(width) / height), {p.x, p.y, 0});
  return {0.5 * (ndc.x + 1) * width, 0.5 * (1 - ndc.y) * height};
}

TEST(PatternCamera, FramingWithOverlaysKeepsTheBoxOutOfThemAndFillsTheRest) {
  const Eigen::AlignedBox2d box(Eigen::Vector2d(-30, 10), Eigen::Vector2d(170, 110));  // 200 x 100 mm
  const int w = 900, h = 600;
  const double right = 150, bottom = 40;
  const double kPx = 1e-3;  // pixels: the matrix is single precision (glm::mat4)
  const PatternCamera cam = PatternCamera::framing(box, w, h, right, bottom, 0.0);
  const glm::dvec2 lo = to_pixels(cam, {-30, 10}, w, h), hi = to_pixels(cam, {170, 110}, w, h);
  // The box is left of the legend strip and above the scale-bar strip, inside the view ...
  EXPECT_GE(lo.x, -kPx);
  EXPECT_LE(hi.x, w - right + kPx);
  EXPECT_GE(hi.y, -kPx);  // top edge (y down)
  EXPECT_LE(lo.y, h - bottom + kPx);
  // ... centred in the free part, and as large as it allows: width-limited here (200/750 > 100/560).
  EXPECT_NEAR(0.5 * (lo.x + hi.x), 0.5 * (w - right), kPx);
  EXPECT_NEAR(0.5 * (lo.y + hi.y), 0.5 * (h - bottom), kPx);
  EXPECT_NEAR(hi.x - lo.x, w - right, kPx);
  // Without overlays it is the aspect framing.
  EXPECT_DOUBLE_EQ(PatternCamera::framing(box, w, h, 0, 0, 0.1).height, PatternCamera::framing(box, 1.5, 0.1).height);
  EXPECT_THROW(PatternCamera::framing(box, w, h, w, 0), InvalidInput);
  EXPECT_THROW(PatternCamera::framing(box, 0, h, 0, 0), InvalidInput);
}

TEST(PatternCamera, PanAndZoom) {
  PatternCamera cam;
  cam.center = {10, 10};
  cam.height = 100;
  cam.pan(50, 20, 200);                                                                // 0.5 mm per pixel
  EXPECT_TRUE(is_approx(glm::dvec3(cam.center, 0.0), glm::dvec3(-15, 20, 0), 1e-12));  // Eigen's default precision
  cam.zoom(0.25);
  EXPECT_DOUBLE_EQ(cam.height, 25.0);
}

}  // namespace
}  // namespace unfurl::render
