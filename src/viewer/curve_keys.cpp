#include "curve_keys.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "curve_actions.h"

namespace unfurl::viewer {

void handle_curve_keys(AppState& state, GLFWwindow* window) {
  CurveTool& tool = state.curve_tool;
  const int keys[] = {GLFW_KEY_BACKSPACE, GLFW_KEY_C, GLFW_KEY_ENTER, GLFW_KEY_KP_ENTER};
  unsigned held = 0;
  for (unsigned k = 0; k < 4; ++k)
    if (glfwGetKey(window, keys[k]) == GLFW_PRESS) held |= 1u << k;
  const unsigned pressed = held & ~tool.keys_held;
  tool.keys_held = held;
  if (!state.source_graph) return;
  if (pressed & 1u) undo_curve_point(tool, *state.source_graph);
  if (pressed & 2u) close_curve(tool, *state.source_graph);
  if (pressed & 12u) finish_curve(tool);
}

}  // namespace unfurl::viewer
