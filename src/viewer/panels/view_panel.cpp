#include <imgui.h>

#include <algorithm>

#include "panels.h"

namespace unfurl::viewer {

void draw_view_panel(AppState& state) {
  render::Scene& s = state.scene;
  ImGui::SetNextWindowPos(ImVec2(10, 44), ImGuiCond_FirstUseEver);  // below the split view's label
  ImGui::SetNextWindowSize(ImVec2(340, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("View");

  const char* modes[] = {"catmull", "flat", "split", "pattern", "heat"};
  int mode = static_cast<int>(s.mode);
  if (ImGui::Combo("view", &mode, modes, IM_ARRAYSIZE(modes))) s.mode = static_cast<render::ViewMode>(mode);

  const char* textures[] = {"plain", "checker", "stripes", "grid"};
  int texture = std::min(static_cast<int>(s.texture.kind), 3);
  if (ImGui::Combo("texture", &texture, textures, IM_ARRAYSIZE(textures))) {
    s.texture.kind = static_cast<render::TextureKind>(texture);
  }
  float square = static_cast<float>(s.texture.square);
  if (ImGui::DragFloat("square (mm)", &square, 0.1f, 0.1f, 1000.0f, "%.1f")) s.texture.square = std::max(square, 0.01f);
  float catmull_square = static_cast<float>(s.catmull_square);
  if (ImGui::DragFloat("Catmull square", &catmull_square, 0.001f, 0.001f, 10.0f, "%.3f")) {
    s.catmull_square = std::max(catmull_square, 1e-4f);
  }

  ImGui::Separator();
  const char* fields[] = {"area distortion (flat)", "area distortion (Catmull)", "height z"};
  int field = static_cast<int>(state.heat_field);
  if (ImGui::Combo("heat field", &field, fields, IM_ARRAYSIZE(fields)))
    state.heat_field = static_cast<HeatField>(field);
  const char* maps[] = {"viridis", "turbo", "diverging"};
  int map = static_cast<int>(s.heat.colormap);
  if (ImGui::Combo("colour map", &map, maps, IM_ARRAYSIZE(maps)))
    s.heat.colormap = static_cast<render::ColormapKind>(map);
  ImGui::Checkbox("automatic range", &s.heat.auto_range);
  if (s.heat.auto_range) {
    ImGui::SameLine();
    ImGui::Checkbox("centre 0", &s.heat.center_zero);
  } else {
    float range[2] = {static_cast<float>(s.heat.min), static_cast<float>(s.heat.max)};
    if (ImGui::DragFloat2("range", range, 0.01f)) {
      s.heat.min = range[0];
      s.heat.max = std::max(range[1], range[0] + 1e-6f);
    }
  }
  ImGui::Checkbox("pattern as heat map", &s.pattern_heat);

  ImGui::Separator();
  ImGui::Checkbox("lighting", &s.surface.lighting);
  ImGui::SameLine();
  ImGui::Checkbox("flat shading", &s.surface.flat_shading);
  ImGui::Checkbox("wireframe", &s.surface.wireframe);
  ImGui::SameLine();
  ImGui::Checkbox("piece colours", &s.surface.color_pieces);
  ImGui::Checkbox("seams", &state.show_seams);
  ImGui::SameLine();
  ImGui::Checkbox("outline", &s.pattern_outline);
  ImGui::SameLine();
  ImGui::Checkbox("scale bar", &s.scale_bar);
  if (ImGui::Button("reset camera (R)")) {
    const ImGuiIO& io = ImGui::GetIO();
    reset_cameras(state, io.DisplaySize.x / std::max(io.DisplaySize.y, 1.0f));
  }
  ImGui::TextDisabled("left drag: orbit  right drag: pan  wheel: zoom");
  ImGui::End();
}

}  // namespace unfurl::viewer
