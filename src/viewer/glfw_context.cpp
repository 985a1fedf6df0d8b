#include "glfw_context.h"

#include <glad/gl.h>
// glad first: GLFW must not include a GL header of its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <string>

#include "core/error.h"

namespace unfurl::viewer {

namespace {

std::string last_glfw_error() {
  const char* description = nullptr;
  const int code = glfwGetError(&description);
  if (code == GLFW_NO_ERROR) return "no GLFW error reported";
  return std::string(description ? description : "unknown") + " (GLFW error " + std::to_string(code) + ")";
}

}  // namespace

GlfwContext::GlfwContext(int width, int height, const std::string& title) {
  if (!glfwInit()) throw GlError(error_message("GlfwContext", "glfwInit failed: " + last_glfw_error()));
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 0);  // the renderer antialiases in its own multisampled framebuffer
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string why = last_glfw_error();
    glfwTerminate();
    throw GlError(error_message("GlfwContext", "cannot create a " + std::to_string(width) + "x" +
                                                   std::to_string(height) + " GL 3.3 core window: " + why));
  }
  glfwMakeContextCurrent(window_);
  if (gladLoadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress)) == 0 || !GLAD_GL_VERSION_3_3) {
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw GlError(error_message("GlfwContext", "gladLoadGL failed or OpenGL 3.3 is not available"));
  }
}

GlfwContext::~GlfwContext() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

void GlfwContext::make_current() { glfwMakeContextCurrent(window_); }

int GlfwContext::width() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return w;
}

int GlfwContext::height() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return h;
}

render::Image GlfwContext::read_pixels() const {
  glFinish();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  return render::read_framebuffer(0, 0, 0, width(), height());
}

void GlfwContext::swap_buffers() { glfwSwapBuffers(window_); }

bool GlfwContext::should_close() const { return glfwWindowShouldClose(window_) != 0; }

}  // namespace unfurl::viewer
