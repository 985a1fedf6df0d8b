#include "render/gl_name.h"

#include "core/error.h"

namespace unfurl::render {

void delete_gl_name(GlKind kind, GLuint name) {
  switch (kind) {
    case GlKind::buffer:
      glDeleteBuffers(1, &name);
      return;
    case GlKind::vertex_array:
      glDeleteVertexArrays(1, &name);
      return;
    case GlKind::texture:
      glDeleteTextures(1, &name);
      return;
    case GlKind::framebuffer:
      glDeleteFramebuffers(1, &name);
      return;
    case GlKind::renderbuffer:
      glDeleteRenderbuffers(1, &name);
      return;
    case GlKind::program:
      glDeleteProgram(name);
      return;
    case GlKind::shader:
      glDeleteShader(name);
      return;
  }
}

GLuint create_gl_name(GlKind kind) {
  GLuint name = 0;
  switch (kind) {
    case GlKind::buffer:
      glGenBuffers(1, &name);
      break;
    case GlKind::vertex_array:
      glGenVertexArrays(1, &name);
      break;
    case GlKind::texture:
      glGenTextures(1, &name);
      break;
    case GlKind::framebuffer:
      glGenFramebuffers(1, &name);
      break;
    case GlKind::renderbuffer:
      glGenRenderbuffers(1, &name);
      break;
    case GlKind::program:
      name = glCreateProgram();
      break;
    case GlKind::shader:
      throw InvalidInput(error_message("create_gl_name", "a shader needs its stage: use glCreateShader"));
  }
  return name;
}

}  // namespace unfurl::render
