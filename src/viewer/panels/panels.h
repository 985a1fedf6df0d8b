#pragma once
/// ImGui panels of the viewer, one free function each (DESIGN.md, convention 5). Each draws its
/// contents into the current ImGui window (the sidebar's section for it), reads and edits the
/// AppState and asks for a new computation (request_flatten) when what it edits changes the result.
#include "../app_state.h"

namespace unfurl::viewer {

/// The fixed sidebar: a window at the top left of state.layout.sidebar_width x the window height
/// (no move, no resize, its own vertical scrollbar) with one collapsing header per panel, in this
/// order: Surface, Method, Pieces, View, Texture, Stats (Surface, Method and View open at first).
void draw_sidebar(AppState& state);

/// Built-in surface with its parameters and grid size, or a mesh file (OBJ, OFF, glTF, GLB).
void draw_surface_panel(AppState& state);

/// Flattening method with its parameters: automatic rule and thresholds, relaxation options.
void draw_method_panel(AppState& state);

/// The pieces with their figures; select, change thresholds (live), delete, re-flatten, pin.
void draw_pieces_panel(AppState& state);

/// View mode, heat field and range, shading options, camera reset.
void draw_view_panel(AppState& state);

/// Texture through the UVs: checker, stripes or grid of a size in mm, or an image file.
void draw_texture_panel(AppState& state);

/// Frame time, progress and cancel, mesh sizes, export and screenshot, GL renderer, the last error.
void draw_stats_panel(AppState& state);

}  // namespace unfurl::viewer
