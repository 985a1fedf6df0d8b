#include "render/shader_program.h"

#include <glm/gtc/type_ptr.hpp>
#include <utility>

#include "core/error.h"
#include "render/shader_sources.h"

namespace unfurl::render {

namespace {

GLenum stage_of(const std::string& name) {
  auto ends_with = [&](std::string_view ext) {
    return name.size() >= ext.size() && name.compare(name.size() - ext.size(), ext.size(), ext) == 0;
  };
  if (ends_with(".vert")) return GL_VERTEX_SHADER;
  if (ends_with(".geom")) return GL_GEOMETRY_SHADER;
  if (ends_with(".frag")) return GL_FRAGMENT_SHADER;
  throw InvalidInput(error_message("shaders/" + name, "unknown shader stage (expected .vert, .geom or .frag)"));
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\0')) s.pop_back();
  return s;
}

std::string shader_log(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
  if (length > 0) glGetShaderInfoLog(shader, length, nullptr, log.data());
  return trimmed(log);
}

std::string program_log(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
  if (length > 0) glGetProgramInfoLog(program, length, nullptr, log.data());
  return trimmed(log);
}

}  // namespace

ShaderProgram::ShaderProgram(const std::vector<ShaderSource>& stages) {
  if (stages.empty()) throw InvalidInput(error_message("ShaderProgram", "no shader stages"));
  std::vector<GlShader> shaders;  // deleted on every exit; a throw deletes program_ too
  std::string names;
  for (const ShaderSource& stage : stages) {
    const GLenum type = stage_of(stage.name);
    names += (names.empty() ? "" : "+") + stage.name;
    GlShader shader(glCreateShader(type));
    if (!shader) throw GlError(error_message("shaders/" + stage.name, "glCreateShader failed (no current context?)"));
    const char* code = stage.code.c_str();
    const GLint length = static_cast<GLint>(stage.code.size());
    glShaderSource(shader.get(), 1, &code, &length);
    glCompileShader(shader.get());
    GLint ok = GL_FALSE;
    glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE)
      throw GlError(error_message("shaders/" + stage.name, "GLSL compile failed: " + shader_log(shader.get())));
    shaders.push_back(std::move(shader));
  }
  program_ = GlProgram::create();
  for (const GlShader& s : shaders) glAttachShader(program_.get(), s.get());
  glLinkProgram(program_.get());
  GLint ok = GL_FALSE;
  glGetProgramiv(program_.get(), GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE)
    throw GlError(error_message("shaders/" + names, "GLSL link failed: " + program_log(program_.get())));
  for (const GlShader& s : shaders) glDetachShader(program_.get(), s.get());
}

ShaderProgram ShaderProgram::from_embedded(const std::vector<std::string_view>& names) {
  std::vector<ShaderSource> stages;
  stages.reserve(names.size());
  for (std::string_view name : names) stages.push_back({std::string(name), std::string(embedded_shader(name))});
  return ShaderProgram(stages);
}

void ShaderProgram::use() const { glUseProgram(program_.get()); }

GLint ShaderProgram::location(const char* name) const { return glGetUniformLocation(program_.get(), name); }

void ShaderProgram::set(const char* name, int value) const { glUniform1i(location(name), value); }
void ShaderProgram::set(const char* name, float value) const { glUniform1f(location(name), value); }
void ShaderProgram::set(const char* name, const glm::vec2& v) const { glUniform2f(location(name), v.x, v.y); }
void ShaderProgram::set(const char* name, const glm::mat2& m) const {
  glUniformMatrix2fv(location(name), 1, GL_FALSE, glm::value_ptr(m));
}
void ShaderProgram::set(const char* name, const glm::mat4& m) const {
  glUniformMatrix4fv(location(name), 1, GL_FALSE, glm::value_ptr(m));
}
void ShaderProgram::set(const char* name, const Eigen::Vector3f& v) const {
  glUniform3f(location(name), v.x(), v.y(), v.z());
}
void ShaderProgram::set(const char* name, const Eigen::Vector4f& v) const {
  glUniform4f(location(name), v.x(), v.y(), v.z(), v.w());
}

}  // namespace unfurl::render
