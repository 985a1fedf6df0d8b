#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <vector>

#include "core/io/length_unit.h"
#include "core/surface/builtin_surfaces.h"
#include "formula_box.h"
#include "panels.h"
#include "path_field.h"

namespace unfurl::viewer {

namespace {

// A new source invalidates the picked curves (their indices refer to the old grid).
void change_source(AppState& state) {
  state.pieces.specs.clear();
  state.selected_piece = -1;
  request_flatten(state);
}

}  // namespace

// The formula box: compiled as it is typed (apply_formula_text), its error in red under it, and the
// formula's parameters as the built-ins' are.
void draw_formula_box(AppState& state) {
  std::vector<char> buf(state.formula_text.begin(), state.formula_text.end());
  buf.resize(state.formula_text.size() + 4096, '\0');
  ImGui::InputTextMultiline("##formula", buf.data(), buf.size(),
                            ImVec2(-FLT_MIN, ImGui::GetTextLineHeight() * 8), ImGuiInputTextFlags_AllowTabInput);
  if (ImGui::IsItemEdited()) apply_formula_text(state, buf.data());
  if (!state.formula_error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.8f, 0.1f, 0.1f, 1.0f));
    ImGui::TextWrapped("%s", state.formula_error.c_str());
    ImGui::PopStyleColor();
  } else {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("x, y, z in u, v; + - * / ^, sin cos tan asin acos atan atan2 sinh cosh tanh exp log sqrt "
                       "abs, pi, e; NAME = F sets a parameter; domain = U0:U1, V0:V1; grid = NUxNV");
    ImGui::PopStyleColor();
  }
  if (!state.use_formula) return;
  for (const FormulaParam& p : state.formula_params) {
    const auto it = state.surface.params.find(p.name);
    double v = it != state.surface.params.end() ? it->second : p.value;
    ImGui::DragScalar(p.name.c_str(), ImGuiDataType_Double, &v, 0.01f * std::max(std::abs(p.default_value), 0.1));
    if (ImGui::IsItemEdited()) state.surface.params[p.name] = v;
    if (ImGui::IsItemDeactivatedAfterEdit()) change_source(state);
  }
}

void draw_surface_panel(AppState& state) {
  int source = state.use_mesh ? 2 : (state.use_formula ? 1 : 0);
  bool switched = ImGui::RadioButton("built-in", &source, 0);
  ImGui::SameLine();
  switched |= ImGui::RadioButton("formula", &source, 1);
  ImGui::SameLine();
  switched |= ImGui::RadioButton("mesh file", &source, 2);
  if (switched) {
    const bool mesh = source == 2;
    if (source == 1 && (state.use_mesh || !state.use_formula)) {
      if (!apply_formula_text(state, state.formula_text)) state.use_formula = true;  // shows the box and its error
    } else if (source == 0 && (state.use_mesh || state.use_formula)) {
      state.use_mesh = state.use_formula = false;
      if (!state.surface.formula.empty()) state.surface = SurfaceSpec{};
      change_source(state);
    } else if (mesh != state.use_mesh && (!mesh || !state.mesh_path.empty())) {
      state.use_mesh = mesh;
      state.use_formula = false;
      change_source(state);
    } else if (mesh) {
      state.use_mesh = true;  // wait for a path
      state.use_formula = false;
    }
  }
  if (state.use_formula) {
    draw_formula_box(state);
  } else if (!state.use_mesh) {
    const std::vector<std::string>& names = builtin_surface_names();
    if (ImGui::BeginCombo("surface", state.surface.name.c_str())) {
      for (const std::string& n : names) {
        if (ImGui::Selectable(n.c_str(), n == state.surface.name) && n != state.surface.name) {
          state.surface = SurfaceSpec{n, {}, 0, 0};
          change_source(state);
        }
      }
      ImGui::EndCombo();
    }
    ImGui::TextWrapped("%s", builtin_surface_doc(state.surface.name).c_str());
    for (const SurfaceParamInfo& p : builtin_surface_params(state.surface.name)) {
      const auto it = state.surface.params.find(p.name);
      double v = it != state.surface.params.end() ? it->second : p.default_value;
      const std::string label = p.unit.empty() ? p.name : p.name + " (" + p.unit + ")";
      ImGui::DragScalar(label.c_str(), ImGuiDataType_Double, &v, 0.01f * std::max(std::abs(p.default_value), 0.1));
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", p.doc.c_str());
      if (ImGui::IsItemEdited()) state.surface.params[p.name] = v;
      if (ImGui::IsItemDeactivatedAfterEdit()) change_source(state);
    }
    auto [dnu, dnv] = builtin_default_grid(state.surface.name);
    int grid[2] = {state.surface.nu > 0 ? state.surface.nu : dnu, state.surface.nv > 0 ? state.surface.nv : dnv};
    ImGui::InputInt2("grid nu x nv", grid);
    if (ImGui::IsItemDeactivatedAfterEdit()) {
      state.surface.nu = std::clamp(grid[0], 2, 20000);
      state.surface.nv = std::clamp(grid[1], 2, 20000);
      change_source(state);
    }
    if (ImGui::Button("default grid and parameters")) {
      state.surface = SurfaceSpec{state.surface.name, {}, 0, 0};
      change_source(state);
    }
  } else {
    const bool enter = path_field("path", state.mesh_path);
    if ((ImGui::Button("load") || enter) && !state.mesh_path.empty()) change_source(state);
    // The file's unit (--units): its coordinates are scaled into mm, so a change reloads it.
    const std::vector<std::string> units = length_unit_names();
    int unit = static_cast<int>(state.mesh_units);
    const char* names[] = {units[0].c_str(), units[1].c_str(), units[2].c_str(), units[3].c_str()};
    if (ImGui::Combo("units", &unit, names, 4)) {
      state.mesh_units = static_cast<LengthUnit>(unit);
      if (!state.mesh_path.empty()) change_source(state);
    }
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("OBJ, OFF, glTF, GLB, STL, PLY, or a CAD file (STEP, IGES: flattened face by face); or drop a file on the window");
    ImGui::PopStyleColor();
  }
  if (state.result) ImGui::TextWrapped("showing: %s", state.result->source->description.c_str());
  if (state.result && !state.result->source->note.empty()) ImGui::TextWrapped("%s", state.result->source->note.c_str());
}

}  // namespace unfurl::viewer
