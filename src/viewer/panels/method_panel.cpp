#include <imgui.h>

#include "core/flatten/methods.h"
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

bool relax_options(RelaxOptions& r) {
  bool changed = false;
  const char* relaxations[] = {"centroid (Bennis 4.2)", "energy (local/global)"};
  int rel = static_cast<int>(r.relaxation);
  if (ImGui::Combo("relaxation", &rel, relaxations, IM_ARRAYSIZE(relaxations))) {
    r.relaxation = static_cast<RelaxOptions::Relaxation>(rel);
    changed = true;
  }
  if (r.relaxation == RelaxOptions::Relaxation::Centroid) {
    const char* updates[] = {"Jacobi (paper)", "damped", "Gauss-Seidel"};
    int up = static_cast<int>(r.update);
    if (ImGui::Combo("update", &up, updates, IM_ARRAYSIZE(updates))) {
      r.update = static_cast<RelaxOptions::Update>(up);
      changed = true;
    }
    if (r.update == RelaxOptions::Update::Damped) {
      const double lo = 0.01, hi = 1.0;
      ImGui::SliderScalar("omega", ImGuiDataType_Double, &r.omega, &lo, &hi, "%.2f");
      changed |= ImGui::IsItemDeactivatedAfterEdit();
    }
    ImGui::InputDouble("variation threshold", &r.variation_threshold, 0, 0, "%.2e");
    changed |= ImGui::IsItemDeactivatedAfterEdit();
    ImGui::InputDouble("divergence factor", &r.divergence_factor, 0, 0, "%.2f");
    changed |= ImGui::IsItemDeactivatedAfterEdit();
    ImGui::InputInt("divergence patience", &r.divergence_patience);
    changed |= ImGui::IsItemDeactivatedAfterEdit();
  } else {
    ImGui::InputDouble("energy tolerance", &r.energy_tolerance, 0, 0, "%.2e");
    changed |= ImGui::IsItemDeactivatedAfterEdit();
  }
  ImGui::InputInt("max iterations", &r.max_iterations);
  changed |= ImGui::IsItemDeactivatedAfterEdit();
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
  if (state.method == "relax") {
    ImGui::Separator();
    ImGui::TextDisabled("relaxation");
    changed |= relax_options(state.relax);
  }
  if (changed) request_flatten(state);
}

}  // namespace unfurl::viewer
