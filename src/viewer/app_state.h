#pragma once
/// All of the viewer's state in one value (DESIGN.md, convention 5): what is loaded, its GPU copies,
/// the scene being shown, mouse interaction, timing, and the last error. Panels and input handlers
/// are free functions that take an AppState&.
#include <optional>
#include <string>

#include "demo_mesh.h"
#include "heat_fields.h"
#include "render/line_buffers.h"
#include "render/mesh_buffers.h"
#include "render/scene.h"

namespace unfurl::viewer {

struct MouseState {
  bool rotating = false;  ///< left button held over the scene
  bool panning = false;   ///< right or middle button held over the scene
  double last_x = 0.0;
  double last_y = 0.0;
  double pending_scroll = 0.0;  ///< wheel steps since the last frame (from the scroll callback)
};

struct FrameStats {
  double last_ms = 0.0;      ///< duration of the last frame
  double smoothed_ms = 0.0;  ///< exponential average
  long long frames = 0;      ///< frames drawn so far
};

struct AppState {
  MeshPair meshes;                                 ///< CPU meshes (Catmull and flattened UVs)
  std::optional<render::MeshBuffers> catmull_gpu;  ///< uploaded once
  std::optional<render::MeshBuffers> flat_gpu;
  std::optional<render::LineBuffers> seams_gpu;
  render::Scene scene;  ///< view mode, cameras, styles (mesh pointers set per frame)
  HeatField heat_field = HeatField::catmull_area;
  std::optional<HeatField> uploaded_heat_field;  ///< which field flat_gpu currently holds
  bool show_seams = true;
  MouseState mouse;
  FrameStats stats;
  std::string gl_renderer;
  std::string error;            ///< last error, shown in the panel
  int max_frames = 0;           ///< --frames N (0: run until closed)
  std::string screenshot_path;  ///< --screenshot PATH, written after the last frame
};

/// Uploads state.meshes to the GPU, frames both cameras and picks texture sizes from the UV extent.
/// Needs a current context. Throws what MeshBuffers throws.
void upload_meshes(AppState& state, double aspect);

/// Makes scene's mesh pointers point at the uploaded buffers and uploads the chosen heat field when it
/// changed. Call once per frame before render_scene.
void prepare_scene(AppState& state);

/// Frames the 3D and pattern cameras on the meshes again.
void reset_cameras(AppState& state, double aspect);

}  // namespace unfurl::viewer
