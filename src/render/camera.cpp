#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"

namespace unfurl::render {

namespace {

constexpr double kHalfPi = std::numbers::pi / 2.0;

void require_aspect(double aspect, const char* where) {
  if (!(aspect > 0.0) || !std::isfinite(aspect)) {
    throw InvalidInput(error_message(where, "aspect must be positive, got " + std::to_string(aspect)));
  }
}

}  // namespace

OrbitCamera OrbitCamera::framing(const Eigen::AlignedBox3d& box, double aspect, double yaw, double pitch) {
  require_aspect(aspect, "OrbitCamera::framing");
  if (box.isEmpty()) throw InvalidInput(error_message("OrbitCamera::framing", "empty bounding box"));
  OrbitCamera c;
  c.target = box.center();
  c.yaw = yaw;
  c.pitch = std::clamp(pitch, -kHalfPi, kHalfPi);
  const double radius = std::max(0.5 * box.diagonal().norm(), 1e-9);
  c.scene_radius = radius;
  // The bounding sphere fits the narrower of the two fields of view.
  const double half_y = 0.5 * c.fov_y;
  const double half_x = std::atan(std::tan(half_y) * aspect);
  const double half = std::min(half_x, half_y);
  c.distance = 1.05 * radius / std::sin(half);
  return c;
}

Eigen::Vector3d OrbitCamera::eye() const {
  const double cp = std::cos(pitch);
  return target + distance * Eigen::Vector3d(cp * std::cos(yaw), cp * std::sin(yaw), std::sin(pitch));
}

Eigen::Vector3d OrbitCamera::forward() const {
  const double cp = std::cos(pitch);
  return -Eigen::Vector3d(cp * std::cos(yaw), cp * std::sin(yaw), std::sin(pitch));
}

Eigen::Vector3d OrbitCamera::right() const { return Eigen::Vector3d(-std::sin(yaw), std::cos(yaw), 0.0); }

Eigen::Vector3d OrbitCamera::up() const { return right().cross(forward()); }

Eigen::Matrix4f OrbitCamera::view_matrix() const {
  const Eigen::Vector3d r = right(), u = up(), f = forward(), e = eye();
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = r.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -r.dot(e);
  m(1, 3) = -u.dot(e);
  m(2, 3) = f.dot(e);
  return m.cast<float>();
}

Eigen::Matrix4f OrbitCamera::projection_matrix(double aspect) const {
  require_aspect(aspect, "OrbitCamera::projection_matrix");
  const double r = std::max(scene_radius, 1e-9);
  const double far_plane = distance + 1.5 * r;
  const double near_plane = std::max(distance - 1.5 * r, far_plane * 1e-4);
  const double t = 1.0 / std::tan(0.5 * fov_y);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = -(far_plane + near_plane) / (far_plane - near_plane);
  p(2, 3) = -2.0 * far_plane * near_plane / (far_plane - near_plane);
  p(3, 2) = -1.0;
  return p.cast<float>();
}

void OrbitCamera::orbit(double dyaw, double dpitch) {
  yaw = std::remainder(yaw + dyaw, 2.0 * std::numbers::pi);
  pitch = std::clamp(pitch + dpitch, -kHalfPi, kHalfPi);
}

void OrbitCamera::pan(double dx, double dy, double viewport_height) {
  if (!(viewport_height > 0.0)) return;
  const double mm_per_px = 2.0 * distance * std::tan(0.5 * fov_y) / viewport_height;
  target += (-dx * mm_per_px) * right() + (dy * mm_per_px) * up();
}

void OrbitCamera::zoom(double factor) {
  if (factor > 0.0 && std::isfinite(factor)) distance = std::max(distance * factor, 1e-6 * scene_radius);
}

PatternCamera PatternCamera::framing(const Eigen::AlignedBox2d& box, double aspect, double margin) {
  require_aspect(aspect, "PatternCamera::framing");
  if (box.isEmpty()) throw InvalidInput(error_message("PatternCamera::framing", "empty UV bounding box"));
  PatternCamera c;
  c.center = box.center();
  const Eigen::Vector2d size = box.sizes() * (1.0 + 2.0 * margin);
  c.height = std::max({size.y(), size.x() / aspect, 1e-9});
  return c;
}

Eigen::Matrix4f PatternCamera::matrix(double aspect) const {
  require_aspect(aspect, "PatternCamera::matrix");
  const double half_h = 0.5 * height;
  const double half_w = half_h * aspect;
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 1.0 / half_w;
  m(1, 1) = 1.0 / half_h;
  m(2, 2) = -1.0;
  m(0, 3) = -center.x() / half_w;
  m(1, 3) = -center.y() / half_h;
  return m.cast<float>();
}

void PatternCamera::pan(double dx, double dy, double viewport_height) {
  if (!(viewport_height > 0.0)) return;
  const double s = mm_per_pixel(viewport_height);
  center += Eigen::Vector2d(-dx * s, dy * s);
}

void PatternCamera::zoom(double factor) {
  if (factor > 0.0 && std::isfinite(factor)) height = std::max(height * factor, 1e-9);
}

}  // namespace unfurl::render
