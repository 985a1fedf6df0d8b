#include "render/camera.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/error.h"

namespace unfurl::render {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector3d project(const Eigen::Matrix4f& view_projection, const Eigen::Vector3d& p) {
  const Eigen::Vector4f clip = view_projection * Eigen::Vector4f(float(p.x()), float(p.y()), float(p.z()), 1.0f);
  return (clip.head<3>() / clip.w()).cast<double>();
}

TEST(OrbitCamera, FramingCentersTheBoxAndKeepsItsCornersInView) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-10, 0, 5), Eigen::Vector3d(30, 20, 45));
  for (double aspect : {0.5, 1.0, 2.0}) {
    const OrbitCamera cam = OrbitCamera::framing(box, aspect, 0.3, 0.7);
    const Eigen::Matrix4f vp = cam.projection_matrix(aspect) * cam.view_matrix();
    EXPECT_LT(project(vp, box.center()).head<2>().norm(), 1e-5);
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d ndc = project(vp, box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
      EXPECT_LE(std::abs(ndc.x()), 1.0) << "aspect " << aspect << " corner " << i;
      EXPECT_LE(std::abs(ndc.y()), 1.0) << "aspect " << aspect << " corner " << i;
      EXPECT_GT(ndc.z(), -1.0);
      EXPECT_LT(ndc.z(), 1.0);
    }
  }
}

TEST(OrbitCamera, TopViewLooksDownZWithXRightAndYUp) {
  OrbitCamera cam;
  cam.yaw = -kPi / 2;
  cam.pitch = kPi / 2;
  cam.distance = 10;
  EXPECT_TRUE(cam.eye().isApprox(Eigen::Vector3d(0, 0, 10), 1e-12));
  EXPECT_TRUE(cam.right().isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
  EXPECT_TRUE(cam.up().isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  const Eigen::Matrix4f vp = cam.projection_matrix(1.0) * cam.view_matrix();
  EXPECT_GT(project(vp, {1, 0, 0}).x(), 0.0);
  EXPECT_GT(project(vp, {0, 1, 0}).y(), 0.0);
}

TEST(OrbitCamera, ViewMatrixIsARigidMotionTakingTheEyeToTheOrigin) {
  OrbitCamera cam;
  cam.target = {1, 2, 3};
  cam.distance = 7;
  cam.yaw = 0.4;
  cam.pitch = -0.3;
  const Eigen::Matrix4d v = cam.view_matrix().cast<double>();
  const Eigen::Matrix3d r = v.topLeftCorner<3, 3>();
  EXPECT_TRUE((r * r.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-6));
  EXPECT_NEAR(r.determinant(), 1.0, 1e-6);
  const Eigen::Vector4d eye = v * cam.eye().homogeneous();
  EXPECT_LT(eye.head<3>().norm(), 1e-4);
  const Eigen::Vector4d target = v * cam.target.homogeneous();
  EXPECT_NEAR(target.z(), -7.0, 1e-4);  // in front, looking down -z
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
  const Eigen::Vector3d p = c2.target;
  const Eigen::Matrix4f before = c2.projection_matrix(1.0) * c2.view_matrix();
  c2.pan(40, 0, height);
  const Eigen::Matrix4f after = c2.projection_matrix(1.0) * c2.view_matrix();
  const double moved_px = (project(after, p).x() - project(before, p).x()) * 0.5 * height;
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
  const Eigen::Matrix4f m = cam.matrix(1.0);
  EXPECT_TRUE(project(m, {0, 50, 0}).isApprox(Eigen::Vector3d(-1, 0, 0), 1e-6));
  EXPECT_TRUE(project(m, {200, 100, 0}).isApprox(Eigen::Vector3d(1, 0.5, 0), 1e-6));
  const PatternCamera wide = PatternCamera::framing(box, 2.0, 0.1);
  EXPECT_DOUBLE_EQ(wide.height, 120.0);  // height-limited at aspect 2, 10% margin each side
  EXPECT_DOUBLE_EQ(wide.mm_per_pixel(240.0), 0.5);
}

TEST(PatternCamera, PanAndZoom) {
  PatternCamera cam;
  cam.center = {10, 10};
  cam.height = 100;
  cam.pan(50, 20, 200);  // 0.5 mm per pixel
  EXPECT_TRUE(cam.center.isApprox(Eigen::Vector2d(-15, 20)));
  cam.zoom(0.25);
  EXPECT_DOUBLE_EQ(cam.height, 25.0);
}

}  // namespace
}  // namespace unfurl::render
