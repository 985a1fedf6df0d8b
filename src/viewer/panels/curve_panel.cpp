#include <imgui.h>

#include <array>
#include <cstring>
#include <string>

#include "../curve_actions.h"
#include "panels.h"
#include "path_field.h"

namespace unfurl::viewer {

namespace {

const ImVec4 kRed(0.9f, 0.2f, 0.2f, 1.0f);

// One line per curve: its points, the smoothing's figures, whether it is smoothed for the cut.
void draw_curve_rows(AppState& state) {
  CurveTool& tool = state.curve_tool;
  int remove = -1;
  for (size_t k = 0; k < tool.curves.size(); ++k) {
    ToolCurve& c = tool.curves[k];
    ImGui::PushID(static_cast<int>(k));
    const bool current = static_cast<int>(k) == tool.current;
    ImGui::Text("%s%s: %s, %zu picks, %zu points", current ? "> " : "", c.name.c_str(), c.closed ? "closed" : "open",
                c.picks.size(), c.jagged.points.size());
    if (ImGui::Checkbox("smooth", &c.smooth)) {
      c.stale = true;
      ++tool.serial;
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("remove")) remove = static_cast<int>(k);
    if (c.pending != 0 || (c.stale && c.smooth && c.jagged.points.size() >= 2)) ImGui::TextDisabled("  smoothing...");
    if (c.smoothed) {
      const SmoothCurveResult& r = *c.smoothed;
      ImGui::TextDisabled("  %zu points, %d steps of %d sweeps (%s), dev %.3g of %.3g mm", r.curve.points.size(),
                          r.iterations, r.sweeps, smooth_stop_name(r.stop), r.max_deviation,
                          tool.smoothing.max_deviation);
      ImGui::TextDisabled("  turning %.3g -> %.3g rad, rose in %d of %d steps", r.turning_before, r.turning_after,
                          turning_rises(r), r.iterations);
      if (!r.problems.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, kRed);
        for (const std::string& p : r.problems) ImGui::TextWrapped("  %s", p.c_str());
        ImGui::PopStyleColor();
      }
    }
    ImGui::PopID();
  }
  if (remove >= 0) remove_curve(tool, remove);
}

}  // namespace

void draw_curve_panel(AppState& state) {
  CurveTool& tool = state.curve_tool;
  if (!state.source_graph) {
    ImGui::TextDisabled("no surface to draw seam curves on");
    return;
  }
  ImGui::Checkbox("draw curves", &tool.active);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("clicks add surface points, joined by shortest paths\nBackspace: undo, C: close, Enter: end");
  if (ImGui::Button("undo")) undo_curve_point(tool, *state.source_graph);
  ImGui::SameLine();
  if (ImGui::Button("close")) close_curve(tool, *state.source_graph);
  ImGui::SameLine();
  if (ImGui::Button("end")) finish_curve(tool);

  // The smoothing's parameters (smooth_surface_curve.h): max deviation, closeness and the mode (the
  // default's compound steps, monotone's one sweep per step, the free iteration); every curve is
  // smoothed again when one changes.
  const double edge = state.source_graph->mean_edge;
  const double dev_lo = 0.05 * edge, dev_hi = 20.0 * edge;
  bool changed = ImGui::SliderScalar("max deviation", ImGuiDataType_Double, &tool.smoothing.max_deviation, &dev_lo,
                                     &dev_hi, "%.3g mm", ImGuiSliderFlags_Logarithmic);
  const double b_lo = 0.0, b_hi = 0.95;
  changed |= ImGui::SliderScalar("closeness", ImGuiDataType_Double, &tool.smoothing.balance, &b_lo, &b_hi, "%.2f");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("0: as smooth as the deviation allows; towards 1: close to the drawn curve");
  if (ImGui::Checkbox("monotone", &tool.smoothing.monotone)) changed = true, tool.smoothing.free = false;
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "every step one sweep, taken only when it does not raise the total turning\n"
        "(slower; it can stop at more turning than the default's steps of up to 10 sweeps)");
  ImGui::SameLine();
  if (ImGui::Checkbox("free", &tool.smoothing.free)) changed = true, tool.smoothing.monotone = false;
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("the free iteration: every sweep taken, the turning can rise; the sweep of least turning");
  if (changed) restale_curves(tool);
  if (tool.smoothed_count > 0)
    ImGui::TextDisabled("smoothed %d curve(s) in %.1f ms", tool.smoothed_count, tool.smooth_ms);
  draw_curve_rows(state);

  ImGui::Separator();
  if (ImGui::Button("cut and flatten")) cut_along_tool_curves(state);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("cut the mesh along the curves, flatten the pieces with %s", state.method.c_str());
  if (state.cuts) {
    ImGui::SameLine();
    if (ImGui::Button("uncut")) uncut(state);
  }
  if (state.result && state.result->cut) ImGui::TextWrapped("%s", describe_cut(*state.result).c_str());

  path_field("curves file", tool.path);
  if (ImGui::Button("save")) save_curves(state);
  ImGui::SameLine();
  if (ImGui::Button("load")) load_curves(state);
  if (!tool.message.empty()) ImGui::TextWrapped("%s", tool.message.c_str());
  if (!tool.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kRed);
    ImGui::TextWrapped("%s", tool.error.c_str());
    ImGui::PopStyleColor();
  }
}

}  // namespace unfurl::viewer
