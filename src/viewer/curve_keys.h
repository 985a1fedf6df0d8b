#pragma once
/// The curve tool's keys, while it is on over a mesh file: Backspace removes the last point, C
/// closes the curve being drawn, Enter ends it open (the next click starts a new curve). Each acts
/// once per press (a key held over several frames acts once).
#include "app_state.h"

struct GLFWwindow;

namespace unfurl::viewer {

/// Applies this frame's presses of the curve tool's keys (call when ImGui does not want the keyboard).
void handle_curve_keys(AppState& state, GLFWwindow* window);

}  // namespace unfurl::viewer
