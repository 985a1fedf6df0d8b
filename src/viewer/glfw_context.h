#pragma once
/// The viewer's GlContext backend: a GLFW 3.3 window with an OpenGL 3.3 core context, functions loaded
/// with glad. GLFW needs an X display (Xvfb in tests; PLATFORM.md).
#include <string>

#include "render/gl_context.h"

struct GLFWwindow;

namespace unfurl::viewer {

/// A window of width x height screen units titled `title`. Initialises GLFW (and terminates it when
/// destroyed); one per process. Throws GlError if GLFW, the window or the GL 3.3 core context cannot be
/// created (the message says why, e.g. no DISPLAY).
class GlfwContext final : public render::GlContext {
 public:
  GlfwContext(int width, int height, const std::string& title);
  ~GlfwContext() override;

  void make_current() override;
  /// Size of the framebuffer in pixels (may differ from the window size on high-DPI screens).
  int width() const override;
  int height() const override;
  /// Reads the back buffer (what the next swap will show), top row first.
  render::Image read_pixels() const override;

  GLFWwindow* window() const { return window_; }
  void swap_buffers();
  bool should_close() const;

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace unfurl::viewer
