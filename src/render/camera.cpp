#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "core/error.h"
#include "render/glm_eigen.h"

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
  c.target = to_glm(Eigen::Vector3d(box.center()));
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

glm::dvec3 OrbitCamera::eye() const {
  const double cp = std::cos(pitch);
  return target + distance * glm::dvec3(cp * std::cos(yaw), cp * std::sin(yaw), std::sin(pitch));
}

glm::dvec3 OrbitCamera::forward() const {
  const double cp = std::cos(pitch);
  return -glm::dvec3(cp * std::cos(yaw), cp * std::sin(yaw), std::sin(pitch));
}

glm::dvec3 OrbitCamera::right() const { return glm::dvec3(-std::sin(yaw), std::cos(yaw), 0.0); }

glm::dvec3 OrbitCamera::up() const { return glm::cross(right(), forward()); }

// GLM matrices are indexed m[column][row].
glm::mat4 OrbitCamera::view_matrix() const {
  const glm::dvec3 r = right(), u = up(), f = forward(), e = eye();
  glm::dmat4 m(1.0);
  for (int k = 0; k < 3; ++k) {
    m[k][0] = r[k];
    m[k][1] = u[k];
    m[k][2] = -f[k];
  }
  m[3][0] = -glm::dot(r, e);
  m[3][1] = -glm::dot(u, e);
  m[3][2] = glm::dot(f, e);
  return glm::mat4(m);
}

glm::mat4 OrbitCamera::projection_matrix(double aspect) const {
  require_aspect(aspect, "OrbitCamera::projection_matrix");
  const double r = std::max(scene_radius, 1e-9);
  const double far_plane = distance + 1.5 * r;
  const double near_plane = std::max(distance - 1.5 * r, far_plane * 1e-4);
  const double t = 1.0 / std::tan(0.5 * fov_y);
  glm::dmat4 p(0.0);
  p[0][0] = t / aspect;
  p[1][1] = t;
  p[2][2] = -(far_plane + near_plane) / (far_plane - near_plane);
  p[3][2] = -2.0 * far_plane * near_plane / (far_plane - near_plane);
  p[2][3] = -1.0;
  return glm::mat4(p);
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
  c.center = to_glm(Eigen::Vector2d(box.center()));
  const glm::dvec2 size = to_glm(Eigen::Vector2d(box.sizes())) * (1.0 + 2.0 * margin);
  c.height = std::max({size.y, size.x / aspect, 1e-9});
  return c;
}

PatternCamera PatternCamera::framing(const Eigen::AlignedBox2d& box, int width, int height, double right, double bottom,
                                     double margin) {
  if (width <= 0 || height <= 0)
    throw InvalidInput(error_message("PatternCamera::framing", "viewport size must be positive"));
  if (box.isEmpty()) throw InvalidInput(error_message("PatternCamera::framing", "empty UV bounding box"));
  const double free_w = width - std::max(right, 0.0), free_h = height - std::max(bottom, 0.0);
  if (!(free_w > 0 && free_h > 0))
    throw InvalidInput(error_message("PatternCamera::framing", "the overlays cover the whole viewport"));
  // The box fills the free part: its height share free_h / height of the view, its width share free_w / width.
  const glm::dvec2 size = to_glm(Eigen::Vector2d(box.sizes())) * (1.0 + 2.0 * margin);
  const double aspect = static_cast<double>(width) / height;
  PatternCamera c;
  c.height = std::max({size.y * height / free_h, size.x * width / free_w / aspect, 1e-9});
  const double mm_per_px = c.height / height;
  // The free part's centre lies (right / 2, bottom / 2) pixels left of and above the viewport's.
  c.center = to_glm(Eigen::Vector2d(box.center())) +
             glm::dvec2(0.5 * std::max(right, 0.0) * mm_per_px, -0.5 * std::max(bottom, 0.0) * mm_per_px);
  return c;
}

glm::mat4 PatternCamera::matrix(double aspect) const {
  require_aspect(aspect, "PatternCamera::matrix");
  const double half_h = 0.5 * height;
  const double half_w = half_h * aspect;
  glm::dmat4 m(1.0);
  m[0][0] = 1.0 / half_w;
  m[1][1] = 1.0 / half_h;
  m[2][2] = -1.0;
  m[3][0] = -center.x / half_w;
  m[3][1] = -center.y / half_h;
  return glm::mat4(m);
}

void PatternCamera::pan(double dx, double dy, double viewport_height) {
  if (!(viewport_height > 0.0)) return;
  const double s = mm_per_pixel(viewport_height);
  center += glm::dvec2(-dx * s, dy * s);
}

void PatternCamera::zoom(double factor) {
  if (factor > 0.0 && std::isfinite(factor)) height = std::max(height * factor, 1e-9);
}

}  // namespace unfurl::render
