#include <imgui.h>
#include <imgui_internal.h>  // the window's cursor extent: what the widgets of this frame reached

#include <algorithm>

#include "panels.h"

namespace unfurl::viewer {

void draw_sidebar(AppState& state) {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(state.layout.sidebar_width), io.DisplaySize.y), ImGuiCond_Always);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoBringToFrontOnFocus;
  if (ImGui::Begin("Unfurl", nullptr, flags)) {
    // Widgets take the width left of their labels (about 12 characters).
    ImGui::PushItemWidth(-12.0f * ImGui::GetFontSize());
    draw_status_line(state);
    ImGui::Separator();
    struct Section {
      const char* title;
      void (*draw)(AppState&);
      bool open;
    };
    const Section sections[] = {{"Surface", draw_surface_panel, true},  {"Method", draw_method_panel, true},
                                {"Pieces", draw_pieces_panel, true},    {"Curves", draw_curve_panel, state.use_mesh},
                                {"View", draw_view_panel, true},
                                {"Texture", draw_texture_panel, false},
                                {"Pattern", draw_pattern_panel, state.scene.mode == render::ViewMode::pattern},
                                {"Stats", draw_stats_panel, false}};
    state.pattern_wanted = false;  // the Pattern panel sets it while it is open
    for (const Section& s : sections) {
      if (ImGui::CollapsingHeader(s.title, s.open ? ImGuiTreeNodeFlags_DefaultOpen : 0)) {
        ImGui::PushID(s.title);
        s.draw(state);
        ImGui::PopID();
        ImGui::Spacing();
      }
    }
    ImGui::PopItemWidth();
    // How far the widest item reached past the sidebar's right edge (0: nothing is clipped). The
    // pieces table scrolls in its own child window and counts only by its own width.
    const ImGuiWindow* w = ImGui::GetCurrentWindow();
    state.sidebar_overflow = std::max(0.0f, w->DC.CursorMaxPos.x - w->WorkRect.Max.x);
  }
  ImGui::End();
}

}  // namespace unfurl::viewer
