#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <vector>

#include "core/analysis/scalar_fields.h"
#include "../overlays.h"
#include "panels.h"

namespace unfurl::viewer {

namespace {
// A manual range starts from the automatic one the map showed (robust, so without its outliers).
void start_manual_range(render::Scene& s) {
  render::HeatStyle automatic = s.heat;
  automatic.auto_range = true;
  try {
    const FieldRange r = render::heat_range(s.flat, automatic);
    s.heat.min = r.min;
    s.heat.max = r.max;
  } catch (const std::exception&) {
    // No field on the pieces yet: keep the last manual range.
  }
}

// Isolines of a vertex field (or the distance from the selected piece's initial curve) over the surface.
void draw_isoline_controls(AppState& state) {
  if (!state.result) return;
  const std::string shown = state.isoline_field.empty() ? "off" : state.isoline_field;
  if (ImGui::BeginCombo("isolines", shown.c_str())) {
    if (ImGui::Selectable("off", state.isoline_field.empty())) state.isoline_field.clear();
    for (const std::string& f : isoline_fields(*state.result)) {
      if (ImGui::Selectable(f.c_str(), f == state.isoline_field)) state.isoline_field = f;
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s", f == kDistanceField ? "geodesic distance (shortest edge paths) from the selected "
                                                      "piece's initial curve"
                                                    : find_field(f).doc.c_str());
    }
    ImGui::EndCombo();
  }
  if (!state.isoline_field.empty()) ImGui::SliderInt("levels", &state.isoline_levels, 1, 100);
}

}  // namespace

void draw_view_panel(AppState& state) {
  render::Scene& s = state.scene;

  const char* modes[] = {"catmull", "flat", "split", "pattern", "heat"};
  int mode = static_cast<int>(s.mode);
  if (ImGui::Combo("view", &mode, modes, IM_ARRAYSIZE(modes))) s.mode = static_cast<render::ViewMode>(mode);

  const std::vector<FieldInfo>& all = scalar_fields();
  if (ImGui::BeginCombo("heat field", state.heat_field.c_str())) {
    for (const FieldInfo& f : all) {
      const bool chosen = f.name == state.heat_field;
      if (ImGui::Selectable(f.name.c_str(), chosen)) {
        state.heat_field = f.name;
        state.heat_dirty = true;
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (%s)\n%s", f.name.c_str(), f.range.c_str(), f.doc.c_str());
      if (chosen) ImGui::SetItemDefaultFocus();
    }
    ImGui::EndCombo();
  }
  const char* maps[] = {"viridis", "turbo", "diverging"};
  int map = static_cast<int>(s.heat.colormap);
  if (ImGui::Combo("colour map", &map, maps, IM_ARRAYSIZE(maps)))
    s.heat.colormap = static_cast<render::ColormapKind>(map);
  if (ImGui::Checkbox("automatic range", &s.heat.auto_range) && !s.heat.auto_range) start_manual_range(s);
  if (s.heat.auto_range) {
    ImGui::SameLine();
    ImGui::Checkbox("centre 0", &s.heat.rule.symmetric);
  } else {
    double range[2] = {s.heat.min, s.heat.max};
    const float speed = static_cast<float>(std::max(1e-9, (s.heat.max - s.heat.min) / 200.0));
    if (ImGui::DragScalarN("range", ImGuiDataType_Double, range, 2, speed, nullptr, nullptr, "%.4g")) {
      s.heat.min = range[0];
      s.heat.max = std::max(range[1], range[0] + 1e-6 * std::max(1.0, std::abs(range[0])));
    }
  }
  draw_isoline_controls(state);
  if (ImGui::Checkbox("pattern as heat map", &s.pattern_heat))  // the legend takes room at the right
    reset_cameras(state, state.layout.target.width, state.layout.target.height);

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
  if (ImGui::Button("reset view (R)")) reset_cameras(state, state.layout.target.width, state.layout.target.height);
  ImGui::TextDisabled("left drag: orbit  right drag: pan  wheel: zoom\nclick a curve: new piece around it");
}

}  // namespace unfurl::viewer
