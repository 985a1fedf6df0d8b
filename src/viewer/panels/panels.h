#pragma once
/// ImGui panels of the viewer, one free function each (DESIGN.md, convention 5). Each draws its
/// contents into the current ImGui window (the sidebar's section for it), reads and edits the
/// AppState and asks for a new computation (request_flatten) when what it edits changes the result.
#include "../app_state.h"

namespace unfurl::viewer {

/// The fixed sidebar: a window at the top left of state.layout.sidebar_width x the window height
/// (no move, no resize, its own vertical scrollbar) with one collapsing header per panel, in this
/// order: Surface, Method, Pieces, Curves, View, Texture, Pattern, Stats (Surface, Method and View open
/// at first; Curves too on a mesh file, Pattern when the view is the pattern).
void draw_sidebar(AppState& state);

/// Built-in surface with its parameters and grid size, or a mesh file (OBJ, OFF, glTF, GLB).
void draw_surface_panel(AppState& state);

/// Flattening method with its parameters: automatic rule and thresholds, relaxation options.
void draw_method_panel(AppState& state);

/// The pieces with their figures; select, change thresholds (live), delete, re-flatten, pin.
void draw_pieces_panel(AppState& state);

/// The curve tool on a mesh file (curve_tool.h): draw seam curves by clicking, their smoothing's max
/// deviation and closeness, each curve's figures, cut and flatten, save and load the curves file.
void draw_curve_panel(AppState& state);

/// View mode, heat field and range, shading options, camera reset.
void draw_view_panel(AppState& state);

/// Texture through the UVs: checker, stripes or grid of a size in mm, or an image file.
void draw_texture_panel(AppState& state);

/// The sewing pattern of the result (pattern_view.h): the command line's pattern and nesting options,
/// the seam-length table (sides over seam_tolerance.h's goal in red), export to SVG, PDF or DXF
/// under a file name, and the reason when the result makes no pattern.
void draw_pattern_panel(AppState& state);

/// Mesh sizes, what the last upload rewrote, the GL renderer, export and screenshot.
void draw_stats_panel(AppState& state);

/// Always shown at the top of the sidebar: frame time, the running computation's progress bar with
/// its cancel button, the status line and the last error (with a dismiss button).
void draw_status_line(AppState& state);

}  // namespace unfurl::viewer
