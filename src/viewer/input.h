#pragma once
/// Mouse interaction: left drag orbits (pans in the pattern view), right or middle drag pans, the wheel
/// zooms; R frames the meshes again. Hovering a built-in surface highlights the isoparametric under
/// the cursor; a left click (press and release within 4 px) picks it as a new piece. On a mesh file
/// with a piece method, hovering shows the vertex under the cursor (and the shortest edge path to it
/// from the last clicked one), a click adds that vertex to the curve being drawn (click_mesh_vertex:
/// the last vertex again grows the piece, the first one closes the curve), Enter grows it as it is
/// and Escape drops it. Files dropped on the window are loaded. Ignored while ImGui wants the mouse or keyboard, or the cursor is outside
/// the scene region (over the sidebar).
#include "app_state.h"

struct GLFWwindow;

namespace unfurl::viewer {

/// Installs the scroll and drop callbacks (before ImGui's, which chains to them) with `state` as the
/// window's user pointer.
void install_input_callbacks(GLFWwindow* window, AppState& state);

/// The isoparametric under window position (x, y) (window units, top-left origin) when the scene
/// occupies `scene` (window units) of the window, or nullopt (outside the scene, pattern view, a mesh
/// file, or a miss).
std::optional<InitialCurve> curve_under(const AppState& state, double x, double y, const WindowRect& scene);

/// Applies this frame's mouse motion, buttons and wheel to the cameras, updates the hovered curve
/// and picks it on a click. Only what happens over the scene (state.layout.scene) counts: a drag
/// or wheel that starts over the sidebar moves nothing; pans and the R key use the scene's size.
void handle_input(AppState& state, GLFWwindow* window);

/// The mesh vertex under window position (x, y): the corner nearest to where the camera ray through
/// it first meets the shown mesh file, or nullopt (not a mesh file, outside the scene, pattern view,
/// a miss). As curve_under for the split view's halves.
std::optional<int> vertex_under(const AppState& state, double x, double y, const WindowRect& scene);

}  // namespace unfurl::viewer
