#pragma once
/// Cameras: an orbit camera (perspective, around a target, z up) for the 3D views and an orthographic
/// 2D camera in millimetres for flat patterns. Plain values: the viewer changes them through the
/// methods below; render_scene reads their matrices. Positions and frames are glm::dvec3 / dvec2,
/// matrices glm::mat4 (column-major, as GL takes them); only framing() reads core data (Eigen bounding
/// boxes), converted through render/glm_eigen.h.
#include <Eigen/Geometry>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace unfurl::render {

/// Perspective camera orbiting `target` at `distance`. The eye sits at
/// target + distance * (cos(pitch) cos(yaw), cos(pitch) sin(yaw), sin(pitch)) with world +z as up, so
/// yaw = -pi/2, pitch = pi/2 looks straight down -z with +x to the right and +y up on screen.
/// Units are those of the mesh (mm); angles in radians.
struct OrbitCamera {
  glm::dvec3 target{0.0, 0.0, 0.0};
  double distance = 3.0;
  double yaw = -0.9;
  double pitch = 0.45;        ///< clamped to [-pi/2, pi/2]
  double fov_y = 0.6981317;   ///< vertical field of view (40 degrees)
  double scene_radius = 1.0;  ///< radius of the scene around target, sets the clip planes

  /// A camera that frames `box` (center as target, whole box visible at aspect `aspect`, with a 5%
  /// margin) from direction (yaw, pitch). Throws InvalidInput for an empty box or aspect <= 0.
  static OrbitCamera framing(const Eigen::AlignedBox3d& box, double aspect = 1.0, double yaw = -0.9,
                             double pitch = 0.45);

  /// Eye position in world coordinates.
  glm::dvec3 eye() const;
  /// Unit vectors of the camera frame in world coordinates (right, up on screen, forward = view direction).
  glm::dvec3 right() const;
  glm::dvec3 up() const;
  glm::dvec3 forward() const;
  /// World-to-view rigid transform (right-handed, looking down -z).
  glm::mat4 view_matrix() const;
  /// OpenGL perspective projection for width / height = aspect; near and far planes bracket the scene
  /// sphere (scene_radius around target).
  glm::mat4 projection_matrix(double aspect) const;

  /// Rotates around the target by (dyaw, dpitch) radians; pitch stays within [-pi/2, pi/2].
  void orbit(double dyaw, double dpitch);
  /// Moves target (and eye) in the view plane by (dx, dy) pixels of a viewport `viewport_height`
  /// pixels high, so that the point under the cursor follows it (dy > 0 moves the scene down).
  void pan(double dx, double dy, double viewport_height);
  /// Multiplies the distance by `factor` (> 0; < 1 zooms in).
  void zoom(double factor);
};

/// Orthographic 2D camera for flat patterns: shows the rectangle centered at `center` (mm, in UV
/// space) that is `height` mm high and height * aspect wide, +u to the right and +v up.
struct PatternCamera {
  glm::dvec2 center{0.0, 0.0};
  double height = 100.0;  ///< visible height in mm

  /// A camera that shows `box` (UV bounds) whole at aspect `aspect`, with `margin` as a share of the
  /// box size on each side. Throws InvalidInput for an empty box or aspect <= 0.
  static PatternCamera framing(const Eigen::AlignedBox2d& box, double aspect = 1.0, double margin = 0.05);
  /// Same, in a viewport of `width` x `height` pixels of which `right` pixels at the right edge and
  /// `bottom` pixels at the bottom are covered by overlays (legend, scale bar): `box` is shown whole
  /// in the rest, centred there. Throws InvalidInput for an empty box, a non-positive size, or
  /// overlays that leave nothing.
  static PatternCamera framing(const Eigen::AlignedBox2d& box, int width, int height, double right, double bottom,
                               double margin = 0.05);

  /// View-projection matrix taking (u, v, 0) to clip space; z is kept in [-1, 1] for |z| <= 1.
  glm::mat4 matrix(double aspect) const;
  /// Millimetres per pixel for a viewport `viewport_height` pixels high.
  double mm_per_pixel(double viewport_height) const { return height / viewport_height; }
  /// Moves the view by (dx, dy) pixels (dy > 0 moves the pattern down).
  void pan(double dx, double dy, double viewport_height);
  /// Multiplies the visible height by `factor` (> 0; < 1 zooms in).
  void zoom(double factor);
};

}  // namespace unfurl::render
