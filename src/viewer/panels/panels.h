#pragma once
/// ImGui panels of the viewer, one free function each (DESIGN.md, convention 5).
#include "../app_state.h"

namespace unfurl::viewer {

/// View mode, texture, checker sizes, heat field and colour map, shading options, camera reset.
void draw_view_panel(AppState& state);

/// Frame time, mesh sizes, GL renderer and the last error.
void draw_stats_panel(AppState& state);

}  // namespace unfurl::viewer
