#include "render/gl_context.h"

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "core/error.h"

namespace unfurl::render {

namespace {

std::string gl_string(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
}

const char* gl_error_name(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    default:
      return "unknown GL error";
  }
}

}  // namespace

GlInfo gl_info() {
  return GlInfo{gl_string(GL_VENDOR), gl_string(GL_RENDERER), gl_string(GL_VERSION),
                gl_string(GL_SHADING_LANGUAGE_VERSION)};
}

void check_gl_error(const std::string& where) {
  const GLenum first = glGetError();
  if (first == GL_NO_ERROR) return;
  // Clear the remaining flags so the next check starts clean.
  for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {
  }
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", first);
  throw GlError(error_message(where, std::string(gl_error_name(first)) + " (" + code + ")"));
}

Image read_framebuffer(GLuint framebuffer, int x, int y, int width, int height) {
  Image image(width, height);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  std::vector<std::uint8_t> bottom_up(static_cast<std::size_t>(width) * height * 4);
  glReadPixels(x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  check_gl_error("read_framebuffer");
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  for (int r = 0; r < height; ++r) {
    std::memcpy(image.rgba.data() + row * r, bottom_up.data() + row * (height - 1 - r), row);
  }
  return image;
}

}  // namespace unfurl::render
