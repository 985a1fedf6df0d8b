#include <imgui.h>

#include <algorithm>

#include "core/flatten/registry.h"
#include "panels.h"

namespace unfurl::viewer {

namespace {

// A threshold pair edited live: every change asks for a new flattening (the worker cancels the
// previous one), so dragging re-flattens as the slider moves.
bool threshold_pair(const char* label, GrowOptions& grow) {
  double t[2] = {grow.threshold_left, grow.threshold_right};
  const double lo = 0.0, hi = 0.5;
  const bool changed = ImGui::SliderScalarN(label, ImGuiDataType_Double, t, 2, &lo, &hi, "%.4f");
  if (changed) {
    grow.threshold_left = t[0];
    grow.threshold_right = t[1];
  }
  return changed;
}

// One widget per option of the method (registry.h), piece options left to the pieces section: a
// combo for a choice, an integer or number field otherwise. A value outside the option's range is
// not applied; the field shows the range and the option's help as its tooltip.
bool method_options(const MethodInfo& m, FlattenOptions& opts) {
  bool changed = false;
  for (const MethodOption& o : m.options) {
    if (o.piece) continue;
    ImGui::PushID(o.name.c_str());
    double v = o.get(opts);
    if (o.kind == MethodOption::Kind::Choice) {
      int k = static_cast<int>(v);
      if (ImGui::BeginCombo(o.name.c_str(), o.choices[static_cast<size_t>(k)].c_str())) {
        for (size_t c = 0; c < o.choices.size(); ++c)
          if (ImGui::Selectable(o.choices[c].c_str(), static_cast<int>(c) == k) && static_cast<int>(c) != k) {
            o.set(opts, static_cast<double>(c));
            changed = true;
          }
        ImGui::EndCombo();
      }
    } else if (o.kind == MethodOption::Kind::Integer) {
      int k = static_cast<int>(v);
      ImGui::InputInt(o.name.c_str(), &k);
      if (ImGui::IsItemDeactivatedAfterEdit() && o.allows(k)) {
        o.set(opts, k);
        changed = true;
      }
    } else {
      ImGui::InputDouble(o.name.c_str(), &v, 0, 0, "%.4g");
      if (ImGui::IsItemDeactivatedAfterEdit() && o.allows(v)) {
        o.set(opts, v);
        changed = true;
      }
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s %s", o.range_text().c_str(), o.help.c_str());
    ImGui::PopID();
  }
  return changed;
}

}  // namespace

void draw_method_panel(AppState& state) {
  bool changed = false;
  if (ImGui::BeginCombo("method", state.method.c_str())) {
    for (const MethodInfo& m : flatten_methods()) {
      const bool usable = state.use_mesh ? m.meshes : m.grids;
      if (!usable) continue;
      if (ImGui::Selectable(m.name.c_str(), m.name == state.method) && m.name != state.method) {
        state.method = m.name;
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  const MethodInfo& info = find_method(state.method);
  ImGui::TextWrapped("%s", info.doc.c_str());
  if (info.pieces && !state.use_mesh) {
    ImGui::Separator();
    ImGui::TextDisabled("automatic pieces");
    const char* rules[] = {"least geodesic curvature", "largest piece"};
    int rule = static_cast<int>(state.pieces.rule);
    if (ImGui::Combo("rule", &rule, rules, IM_ARRAYSIZE(rules))) {
      state.pieces.rule = static_cast<AutoRule>(rule);
      changed = true;
    }
    changed |= threshold_pair("thresholds L/R", state.pieces.auto_grow);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("also the thresholds a newly picked curve starts with");
    changed |= ImGui::Checkbox("cover the rest automatically", &state.pieces.auto_cover);
    if (ImGui::Button("automatic placement")) {
      state.pieces.auto_cover = true;
      changed = true;
    }
    ImGui::SameLine();
    if (ImGui::Button("clear picks")) {
      state.pieces.specs.clear();
      state.selected_piece = -1;
      changed = true;
    }
  }
  if (std::any_of(info.options.begin(), info.options.end(), [](const MethodOption& o) { return !o.piece; })) {
    ImGui::Separator();
    ImGui::TextDisabled("%s options", info.name.c_str());
    changed |= method_options(info, state.options);
  }
  if (changed) request_flatten(state);
}

}  // namespace unfurl::viewer
