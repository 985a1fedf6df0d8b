#pragma once
/// Mouse interaction: left drag orbits (pans in the pattern view), right or middle drag pans, the wheel
/// zooms; R frames the meshes again. Ignored while ImGui wants the mouse or keyboard.
#include "app_state.h"

struct GLFWwindow;

namespace unfurl::viewer {

/// Installs the scroll callback (before ImGui's, which chains to it) with `state` as the window's
/// user pointer.
void install_input_callbacks(GLFWwindow* window, AppState& state);

/// Applies this frame's mouse motion, buttons and wheel to the cameras.
void handle_input(AppState& state, GLFWwindow* window);

}  // namespace unfurl::viewer
