#include <imgui.h>

#include <algorithm>
#include <array>
#include <cstring>

#include "panels.h"
#include "path_field.h"

namespace unfurl::viewer {

void draw_texture_panel(AppState& state) {
  render::TextureStyle& t = state.scene.texture;
  const char* kinds[] = {"plain", "checker", "stripes", "grid", "image"};
  int kind = static_cast<int>(t.kind);
  if (ImGui::Combo("pattern", &kind, kinds, IM_ARRAYSIZE(kinds))) {
    if (kind == static_cast<int>(render::TextureKind::image) && !state.image) {
      state.error = "texture: load an image file first";
    } else {
      t.kind = static_cast<render::TextureKind>(kind);
    }
  }
  double square = t.square;
  if (ImGui::DragScalar("square (mm)", ImGuiDataType_Double, &square, 0.1f)) t.square = std::max(square, 0.01);
  if (t.kind == render::TextureKind::grid) ImGui::SliderFloat("line width", &t.grid_line, 0.01f, 0.5f, "%.2f");
  ImGui::ColorEdit3("colour a", t.color_a.data(), ImGuiColorEditFlags_NoInputs);
  ImGui::SameLine();
  ImGui::ColorEdit3("colour b", t.color_b.data(), ImGuiColorEditFlags_NoInputs);
  const bool enter = path_field("image", state.image_path);
  ImGui::SameLine();
  if ((ImGui::Button("load") || enter) && !state.image_path.empty()) {
    try {
      state.image.emplace(render::ImageTexture::load(state.image_path));
      t.kind = render::TextureKind::image;
    } catch (const std::exception& e) {
      state.error = e.what();
    }
  }
}

}  // namespace unfurl::viewer
