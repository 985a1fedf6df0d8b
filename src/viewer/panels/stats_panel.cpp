#include <imgui.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <string>

#include "../export.h"
#include "core/io/mesh_file.h"
#include "panels.h"

namespace unfurl::viewer {

namespace {

// A path field; returns true when Enter was pressed in it.
bool path_field(const char* label, std::string& path) {
  std::array<char, 1024> buf{};
  std::strncpy(buf.data(), path.c_str(), buf.size() - 1);
  const bool enter = ImGui::InputText(label, buf.data(), buf.size(), ImGuiInputTextFlags_EnterReturnsTrue);
  path = buf.data();
  return enter;
}

}  // namespace

void draw_status_line(AppState& state) {
  ImGui::Text("frame %.2f ms (%.0f fps)", state.stats.smoothed_ms,
              state.stats.smoothed_ms > 0 ? 1000.0 / state.stats.smoothed_ms : 0.0);
  if (state.worker.busy()) {
    ImGui::ProgressBar(static_cast<float>(state.worker.fraction()), ImVec2(-80, 0));
    ImGui::SameLine();
    if (ImGui::Button("cancel")) state.worker.cancel();
  }
  ImGui::TextWrapped("%s", state.status.c_str());
  if (state.result && !state.result->problems.empty()) {
    // The result's self-check: what is wrong with what is shown, in red, until the next result.
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.9f, 0.2f, 0.2f, 1.0f));
    for (const std::string& line : problem_lines(*state.result)) ImGui::TextWrapped("%s", line.c_str());
    ImGui::PopStyleColor();
  }
  if (!state.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.9f, 0.2f, 0.2f, 1.0f));
    ImGui::TextWrapped("%s", state.error.c_str());
    ImGui::PopStyleColor();
    if (ImGui::Button("dismiss")) state.error.clear();
  }
}

void draw_stats_panel(AppState& state) {
  if (state.result) {
    const Flattening& f = state.result->flat;
    ImGui::TextWrapped("%d vertices, %d faces, %d pieces", static_cast<int>(f.source_V.rows()),
                       static_cast<int>(f.piece.size()), f.num_pieces);
    ImGui::TextWrapped("GPU: %s", state.last_upload.c_str());
  }
  ImGui::TextWrapped("GL: %s, %s", state.gl_renderer.c_str(),
                     state.msaa_samples > 1 ? (std::to_string(state.msaa_samples) + "x MSAA").c_str() : "no MSAA");

  ImGui::Separator();
  // Export and screenshot: the suggested names (source and method) never replace a file; a name
  // that exists asks before it is overwritten.
  auto save = [&](const std::string& path, bool screenshot) {
    if (screenshot) {
      state.screenshot_requested = true;
      return;
    }
    try {
      export_flattening(state.result->flat, path, shown_gltf_choice(state.scene.texture, state.image_path, state.gltf_layout));
      state.status = "wrote " + path;
      if (path == state.export_suggestion)  // the next export gets a new name
        state.export_path = state.export_suggestion = next_free_path(path);
    } catch (const std::exception& e) {
      state.error = e.what();
    }
  };
  auto ask_or_save = [&](const std::string& path, bool screenshot) {
    std::error_code ec;
    if (std::filesystem::exists(path, ec)) {
      state.confirm_overwrite = path;
    } else {
      save(path, screenshot);
    }
  };
  const bool enter = path_field("##export", state.export_path);
  ImGui::SameLine();
  if ((ImGui::Button("export") || enter) && state.result) ask_or_save(state.export_path, false);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip(".gltf / .glb (with texture coordinates), .obj, .off");
  const std::string ext = mesh_file_extension(state.export_path);
  if (ext == ".gltf" || ext == ".glb") {
    // The glTF export's layout and the texture it carries (the one shown, at its square).
    const char* layouts[] = {"3d", "flat", "both"};
    int layout = static_cast<int>(state.gltf_layout);
    if (ImGui::Combo("glTF layout", &layout, layouts, IM_ARRAYSIZE(layouts))) state.gltf_layout = static_cast<GltfLayout>(layout);
    ImGui::TextWrapped("%s", gltf_choice_line(shown_gltf_choice(state.scene.texture, state.image_path, state.gltf_layout)).c_str());
  }
  const bool shot_enter = path_field("##shot", state.screenshot_path);
  ImGui::SameLine();
  if (ImGui::Button("screenshot") || shot_enter) ask_or_save(state.screenshot_path, true);
  if (!state.confirm_overwrite.empty()) {
    ImGui::TextWrapped("%s exists.", state.confirm_overwrite.c_str());
    if (ImGui::Button("overwrite")) {
      save(state.confirm_overwrite, state.confirm_overwrite == state.screenshot_path);
      state.confirm_overwrite.clear();
    }
    ImGui::SameLine();
    if (ImGui::Button("keep it")) state.confirm_overwrite.clear();
  }
}

}  // namespace unfurl::viewer
