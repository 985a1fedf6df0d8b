#include "input.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cmath>

#include "picking.h"

namespace unfurl::viewer {

namespace {

void on_scroll(GLFWwindow* window, double /*dx*/, double dy) {
  auto* state = static_cast<AppState*>(glfwGetWindowUserPointer(window));
  if (state) state->mouse.pending_scroll += dy;
}

void on_drop(GLFWwindow* window, int count, const char** paths) {
  auto* state = static_cast<AppState*>(glfwGetWindowUserPointer(window));
  if (state && count > 0 && paths[0]) state->pending_drop = paths[0];
}

}  // namespace

void install_input_callbacks(GLFWwindow* window, AppState& state) {
  glfwSetWindowUserPointer(window, &state);
  glfwSetScrollCallback(window, on_scroll);
  glfwSetDropCallback(window, on_drop);
}

std::optional<InitialCurve> curve_under(const AppState& state, double x, double y, int win_w, int win_h) {
  if (!state.result || !state.result->source->grid) return std::nullopt;
  const render::ViewMode mode = state.scene.mode;
  if (mode == render::ViewMode::pattern || win_w <= 0 || win_h <= 0) return std::nullopt;
  double vx = x, vw = win_w;
  if (mode == render::ViewMode::split) {
    const double half = std::floor(win_w / 2.0);
    vw = x < half ? half : win_w - half;
    if (x >= half) vx = x - half;
  }
  const SampledGrid& g = *state.result->source->grid;
  const std::optional<GridHit> hit = pick_grid(g, camera_ray(state.scene.camera, vx, y, vw, win_h));
  if (!hit) return std::nullopt;
  return nearest_isoparametric(*hit, g);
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
  const bool pressed = left && !m.left_was_down;
  const bool released = !left && m.left_was_down;
  m.left_was_down = left;
  if (pressed) {
    m.press_x = x;
    m.press_y = y;
  }
  const bool click = released && m.rotating && std::hypot(x - m.press_x, y - m.press_y) < 4.0;
  if (!left) m.rotating = false;
  if (!right) m.panning = false;
  if (!io.WantCaptureMouse) {
    if (pressed) m.rotating = true;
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

  // Hover: recomputed when the cursor, the camera or the result changed (hover.x = -1 forces it).
  const bool scrolled = m.pending_scroll != 0.0;
  m.pending_scroll = 0.0;
  if (io.WantCaptureMouse || m.panning) {
    state.hover.curve.reset();
    state.hover.x = -1.0;
  } else if (x != state.hover.x || y != state.hover.y || dx != 0.0 || dy != 0.0 || scrolled) {
    state.hover.curve = curve_under(state, x, y, win_w, win_h);
    state.hover.x = x;
    state.hover.y = y;
  }
  if (click && !io.WantCaptureMouse && state.hover.curve) pick_curve(state, *state.hover.curve);
  if (!io.WantCaptureKeyboard && glfwGetKey(window, GLFW_KEY_R) == GLFW_PRESS) {
    reset_cameras(state, static_cast<double>(win_w) / std::max(win_h, 1));
  }
}

}  // namespace unfurl::viewer
