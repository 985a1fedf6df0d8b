#include "input.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cmath>

namespace unfurl::viewer {

namespace {

void on_scroll(GLFWwindow* window, double /*dx*/, double dy) {
  auto* state = static_cast<AppState*>(glfwGetWindowUserPointer(window));
  if (state) state->mouse.pending_scroll += dy;
}

}  // namespace

void install_input_callbacks(GLFWwindow* window, AppState& state) {
  glfwSetWindowUserPointer(window, &state);
  glfwSetScrollCallback(window, on_scroll);
}

void handle_input(AppState& state, GLFWwindow* window) {
  const ImGuiIO& io = ImGui::GetIO();
  MouseState& m = state.mouse;
  double x = 0.0, y = 0.0;
  glfwGetCursorPos(window, &x, &y);
  int win_w = 1, win_h = 1;
  glfwGetWindowSize(window, &win_w, &win_h);
  const double dx = x - m.last_x, dy = y - m.last_y;
  m.last_x = x;
  m.last_y = y;

  const bool left = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  const bool right = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
                     glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  // A drag belongs to the scene only if it started outside ImGui's windows.
  if (!left) m.rotating = false;
  if (!right) m.panning = false;
  if (!io.WantCaptureMouse) {
    if (left && !m.rotating) m.rotating = true;
    if (right && !m.panning) m.panning = true;
  }
  const bool pattern = state.scene.mode == render::ViewMode::pattern;
  if ((m.rotating && pattern) || m.panning) {
    if (pattern) {
      state.scene.pattern_camera.pan(dx, dy, win_h);
    } else {
      state.scene.camera.pan(dx, dy, win_h);
    }
  } else if (m.rotating) {
    state.scene.camera.orbit(-dx * 0.008, dy * 0.008);
  }
  if (m.pending_scroll != 0.0 && !io.WantCaptureMouse) {
    const double factor = std::pow(0.9, m.pending_scroll);
    if (pattern) {
      state.scene.pattern_camera.zoom(factor);
    } else {
      state.scene.camera.zoom(factor);
    }
  }
  m.pending_scroll = 0.0;
  if (!io.WantCaptureKeyboard && glfwGetKey(window, GLFW_KEY_R) == GLFW_PRESS) {
    reset_cameras(state, static_cast<double>(win_w) / std::max(win_h, 1));
  }
}

}  // namespace unfurl::viewer
