#pragma once
/// The one boundary between the core's algebra (Eigen) and the GL side's (GLM): core data such as
/// TriMesh V rows, grid points, placements and bounding boxes enter cameras, picking and uniforms
/// through these conversions. Values are copied component by component, without rounding (double
/// stays double; narrowing to float happens where GL wants float, through glm's own casts).
#include <Eigen/Core>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace unfurl::render {

/// Eigen to GLM (same scalar type).
inline glm::dvec2 to_glm(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }
inline glm::dvec3 to_glm(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

/// GLM to Eigen (same scalar type).
inline Eigen::Vector2d to_eigen(const glm::dvec2& v) { return {v.x, v.y}; }
inline Eigen::Vector3d to_eigen(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

}  // namespace unfurl::render
