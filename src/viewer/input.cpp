#include "input.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cmath>

#include "core/flatten/registry.h"
#include "curve_actions.h"
#include "curve_keys.h"
#include "mesh_picking.h"
#include "picking.h"
#include "scene_ray.h"

namespace unfurl::viewer {

namespace {

// A press and release closer than this (window units) are a click, not a drag.
constexpr double kClickTravel = 4.0;

void on_scroll(GLFWwindow* window, double /*dx*/, double dy) {
  auto* state = static_cast<AppState*>(glfwGetWindowUserPointer(window));
  if (state) state->mouse.pending_scroll += dy;
}

// The cursor's position as each motion event arrives, in order with the button events.
void on_cursor_pos(GLFWwindow* window, double x, double y) {
  auto* state = static_cast<AppState*>(glfwGetWindowUserPointer(window));
  if (!state) return;
  state->mouse.has_cursor_event = true;
  state->mouse.cursor_event_x = x;
  state->mouse.cursor_event_y = y;
}

// The cursor where a button went down or came up: the last motion event before the button event
// (GLFW delivers a window's events in order), not where the cursor is when the next frame runs.
void on_mouse_button(GLFWwindow* window, int button, int action, int /*mods*/) {
  auto* state = static_cast<AppState*>(glfwGetWindowUserPointer(window));
  if (!state) return;
  MouseState& m = state->mouse;
  double x = m.cursor_event_x, y = m.cursor_event_y;
  if (!m.has_cursor_event) glfwGetCursorPos(window, &x, &y);
  const bool is_right = button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE;
  if (action == GLFW_RELEASE) {
    if (button == GLFW_MOUSE_BUTTON_LEFT) {
      if (m.callback_left_down && std::hypot(x - m.callback_press_x, y - m.callback_press_y) < kClickTravel)
        m.clicks.emplace_back(x, y);
      m.callback_left_down = false;
      m.has_left_release = true;
      m.left_release_x = x;
      m.left_release_y = y;
    } else if (is_right) {
      m.has_right_release = true;
      m.right_release_x = x;
      m.right_release_y = y;
    }
    return;
  }
  if (action != GLFW_PRESS) return;
  if (button == GLFW_MOUSE_BUTTON_LEFT) {
    m.callback_left_down = true;
    m.callback_press_x = x;
    m.callback_press_y = y;
    m.has_left_event = true;
    m.left_event_x = x;
    m.left_event_y = y;
  } else if (is_right) {
    m.has_right_event = true;
    m.right_event_x = x;
    m.right_event_y = y;
  }
}

void on_drop(GLFWwindow* window, int count, const char** paths) {
  auto* state = static_cast<AppState*>(glfwGetWindowUserPointer(window));
  if (state && count > 0 && paths[0]) state->pending_drop = paths[0];
}

}  // namespace

void install_input_callbacks(GLFWwindow* window, AppState& state) {
  glfwSetWindowUserPointer(window, &state);
  // Buttons and keys are polled once per frame; a click or key tap shorter than a frame (likely on
  // a software renderer) would otherwise be lost. Sticky input reports the press in the next frame
  // and the release in the one after. (ImGui has its own callbacks and is not affected.)
  glfwSetInputMode(window, GLFW_STICKY_MOUSE_BUTTONS, GLFW_TRUE);
  glfwSetInputMode(window, GLFW_STICKY_KEYS, GLFW_TRUE);
  glfwSetScrollCallback(window, on_scroll);
  glfwSetCursorPosCallback(window, on_cursor_pos);
  glfwSetMouseButtonCallback(window, on_mouse_button);
  glfwSetDropCallback(window, on_drop);
}

std::optional<InitialCurve> curve_under(const AppState& state, double x, double y, const WindowRect& scene) {
  if (!state.result || !state.result->source->grid) return std::nullopt;
  const std::optional<Ray> ray = scene_ray(state.scene, x, y, scene);
  if (!ray) return std::nullopt;
  const SampledGrid& g = *state.result->source->grid;
  const std::optional<GridHit> hit = pick_grid(g, *ray);
  if (!hit) return std::nullopt;
  return nearest_isoparametric(*hit, g);
}

std::optional<int> vertex_under(const AppState& state, double x, double y, const WindowRect& scene) {
  if (!state.result || !state.result->source->mesh) return std::nullopt;
  const std::optional<Ray> ray = scene_ray(state.scene, x, y, scene);
  if (!ray) return std::nullopt;
  const TriMesh& mesh = *state.result->source->mesh;
  const std::optional<MeshHit> hit = pick_mesh(mesh, *ray);
  if (!hit) return std::nullopt;
  return nearest_corner(mesh, *hit);
}

void handle_input(AppState& state, GLFWwindow* window) {
  const ImGuiIO& io = ImGui::GetIO();
  MouseState& m = state.mouse;
  double x = 0.0, y = 0.0;
  glfwGetCursorPos(window, &x, &y);
  const WindowRect& scene = state.layout.scene;
  const bool over_scene = scene.contains(x, y) && !io.WantCaptureMouse;
  const double prev_x = m.last_x, prev_y = m.last_y;
  double dx = x - prev_x, dy = y - prev_y;
  m.last_x = x;
  m.last_y = y;

  const bool left = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  const bool right = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
                     glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  const bool pressed = left && !m.left_was_down;
  const bool released = !left && m.left_was_down;
  m.left_was_down = left;
  const bool right_pressed = right && !m.right_was_down;
  m.right_was_down = right;
  // Where the button went down: the callback's position when it saw the press (the frame may come
  // hundreds of milliseconds later on a software renderer), else the cursor now.
  double down_x = x, down_y = y;
  if (pressed) {
    if (m.has_left_event) {
      down_x = m.left_event_x;
      down_y = m.left_event_y;
    }
  } else if (right_pressed && m.has_right_event) {
    down_x = m.right_event_x;
    down_y = m.right_event_y;
  }
  if (pressed) m.has_left_event = false;
  if (right_pressed) m.has_right_event = false;
  const bool right_released = !right && m.panning;
  // A drag that ended since the last frame moves the camera up to where its button came up.
  double up_x = x, up_y = y;
  if (released && m.has_left_release) {
    up_x = m.left_release_x;
    up_y = m.left_release_y;
  } else if (right_released && m.has_right_release) {
    up_x = m.right_release_x;
    up_y = m.right_release_y;
  }
  if (!left) m.has_left_release = false;
  if (!right) m.has_right_release = false;
  if (released && m.rotating && !pressed) {
    const bool pan = state.scene.mode == render::ViewMode::pattern;
    const double ex = up_x - prev_x, ey = up_y - prev_y;
    if (pan) {
      state.scene.pattern_camera.pan(ex, ey, scene.height);
    } else {
      state.scene.camera.orbit(-ex * 0.008, ey * 0.008);
    }
  } else if (right_released && !right_pressed) {
    const double ex = up_x - prev_x, ey = up_y - prev_y;
    if (state.scene.mode == render::ViewMode::pattern) {
      state.scene.pattern_camera.pan(ex, ey, scene.height);
    } else {
      state.scene.camera.pan(ex, ey, scene.height);
    }
  }
  if (!left) m.rotating = false;
  if (!right) m.panning = false;
  // A drag belongs to the scene only if it started over the scene (not the sidebar or a popup).
  const bool down_over_scene = scene.contains(down_x, down_y) && !io.WantCaptureMouse;
  if (down_over_scene) {
    if (pressed) m.rotating = true;
    if (right_pressed) m.panning = true;
  }
  const bool pattern = state.scene.mode == render::ViewMode::pattern;
  // A drag moves the camera from where its button went down: the cursor's travel before the press is
  // not part of it, its travel since the press (in this frame too) is, so the camera turns by the
  // drag's length whatever the frame rate.
  if (pressed || right_pressed) {
    dx = x - down_x;
    dy = y - down_y;
  }
  if ((m.rotating && pattern) || m.panning) {
    if (pattern) {
      state.scene.pattern_camera.pan(dx, dy, scene.height);
    } else {
      state.scene.camera.pan(dx, dy, scene.height);
    }
  } else if (m.rotating) {
    state.scene.camera.orbit(-dx * 0.008, dy * 0.008);
  }
  if (m.pending_scroll != 0.0 && over_scene) {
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
  // On a mesh file, only a method that grows pieces around picked curves shows the vertex under the cursor.
  const bool mesh_picks = state.use_mesh && find_method(state.method).pieces && find_method(state.method).meshes &&
                          !state.curve_tool.active;  // the curve tool's clicks are its own
  if (!over_scene || m.panning) {
    state.hover.curve.reset();
    state.hover.vertex.reset();
    state.hover.x = -1.0;
  } else if (x != state.hover.x || y != state.hover.y || dx != 0.0 || dy != 0.0 || scrolled) {
    state.hover.curve = state.curve_tool.active ? std::nullopt : curve_under(state, x, y, scene);
    state.hover.vertex = mesh_picks ? vertex_under(state, x, y, scene) : std::nullopt;
    state.hover.x = x;
    state.hover.y = y;
  }
  // Every click since the last frame, where it was made (over the scene, not under an ImGui window).
  const std::vector<std::pair<double, double>> clicks = std::move(m.clicks);
  m.clicks.clear();
  for (const auto& [cx, cy] : clicks) {
    if (!scene.contains(cx, cy) || io.WantCaptureMouse) continue;
    if (state.curve_tool.active) {  // on a mesh file or a surface, the curve tool's clicks are its own
      click_curve_point(state, cx, cy);
      continue;
    }
    if (const std::optional<InitialCurve> c = curve_under(state, cx, cy, scene)) pick_curve(state, *c);
    if (state.use_mesh) {
      const std::optional<int> v = vertex_under(state, cx, cy, scene);
      if (v) click_mesh_vertex(state, *v);
    }
  }
  if (!io.WantCaptureKeyboard && state.curve_tool.active) handle_curve_keys(state, window);
  // The curve tool's preview of the next leg, after the clicks and keys of this frame changed the curve.
  if (state.curve_tool.active) {
    const bool free = over_scene && !m.panning && !m.rotating;
    update_curve_preview(state, free ? std::optional(std::pair{x, y}) : std::nullopt,
                         x != m.preview_x || y != m.preview_y || dx != 0.0 || dy != 0.0 || scrolled);
    m.preview_x = x;
    m.preview_y = y;
  }
  if (!io.WantCaptureKeyboard && state.use_mesh && !state.draft.vertices.empty()) {
    if (glfwGetKey(window, GLFW_KEY_ENTER) == GLFW_PRESS || glfwGetKey(window, GLFW_KEY_KP_ENTER) == GLFW_PRESS)
      finish_draft(state);
    if (glfwGetKey(window, GLFW_KEY_ESCAPE) == GLFW_PRESS) state.draft = DraftCurve{};
  }
  const bool ctrl = glfwGetKey(window, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
                    glfwGetKey(window, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
  if (ctrl && glfwGetKey(window, GLFW_KEY_Q) == GLFW_PRESS) glfwSetWindowShouldClose(window, GLFW_TRUE);
  if (!io.WantCaptureKeyboard && !ctrl && glfwGetKey(window, GLFW_KEY_R) == GLFW_PRESS) {
    reset_cameras(state, state.layout.target.width, state.layout.target.height);
  }
}

}  // namespace unfurl::viewer
