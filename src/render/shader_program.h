#pragma once
/// GLSL program objects: compile and link vertex / geometry / fragment stages, set uniforms by name.
#include <glad/gl.h>

#include <Eigen/Core>
#include <glm/mat2x2.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "render/gl_name.h"

namespace unfurl::render {

/// One shader stage: the file name it came from (used in error messages; the stage is taken from its
/// extension: .vert, .geom, .frag) and its GLSL source.
struct ShaderSource {
  std::string name;  ///< e.g. "mesh.frag"
  std::string code;
};

/// A linked GLSL program. Move-only; deletes the program when destroyed (the context must be current).
class ShaderProgram {
 public:
  /// Compiles and links the given stages. Throws GlError whose message names the shader file
  /// ("shaders/mesh.frag: GLSL compile failed: 0:12(3): error: ...", the info log on one line) on a
  /// compile error, names all files on a link error, and InvalidInput for an unknown extension.
  explicit ShaderProgram(const std::vector<ShaderSource>& stages);
  /// Compiles and links embedded shader files by name, e.g. from_embedded({"mesh.vert", "mesh.frag"}).
  static ShaderProgram from_embedded(const std::vector<std::string_view>& names);

  GLuint id() const { return program_.get(); }
  /// Makes this the current program.
  void use() const;
  /// Uniform location, -1 if the program has no active uniform of that name (setting it is a no-op).
  GLint location(const char* name) const;

  /// Set a uniform of the current program (call use() first). Matrices and positions come as GLM
  /// (the GL side's algebra); colours as the Eigen values the scene styles hold.
  void set(const char* name, int value) const;
  void set(const char* name, float value) const;
  void set(const char* name, const glm::vec2& value) const;
  void set(const char* name, const glm::mat2& value) const;
  void set(const char* name, const glm::mat4& value) const;
  void set(const char* name, const Eigen::Vector3f& value) const;
  void set(const char* name, const Eigen::Vector4f& value) const;

 private:
  GlProgram program_;
};

}  // namespace unfurl::render
