#include <imgui.h>

#include "panels.h"

namespace unfurl::viewer {

void draw_stats_panel(AppState& state) {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - 330, 44), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(320, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("Stats");
  ImGui::Text("frame %.2f ms (%.0f fps)", state.stats.smoothed_ms,
              state.stats.smoothed_ms > 0 ? 1000.0 / state.stats.smoothed_ms : 0.0);
  ImGui::Text("%s", state.meshes.source.c_str());
  ImGui::Text("%d vertices, %d faces", state.meshes.flat.num_vertices(), state.meshes.flat.num_faces());
  if (state.flat_gpu) ImGui::Text("%d pieces", state.flat_gpu->num_pieces());
  ImGui::TextWrapped("GL: %s", state.gl_renderer.c_str());
  if (!state.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.9f, 0.2f, 0.2f, 1.0f));
    ImGui::TextWrapped("%s", state.error.c_str());
    ImGui::PopStyleColor();
    if (ImGui::Button("dismiss")) state.error.clear();
  }
  ImGui::End();
}

}  // namespace unfurl::viewer
