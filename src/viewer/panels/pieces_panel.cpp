#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "core/flatten/registry.h"

#include "panels.h"

namespace unfurl::viewer {

namespace {

float dispersion_at(void* data, int i) {
  const auto* d = static_cast<const std::vector<double>*>(data);
  return static_cast<float>((*d)[static_cast<size_t>(i)]);
}

void piece_details(AppState& state, int k) {
  const FlattenOutput& r = *state.result;
  const ChartFigures& fig = r.flat.charts[static_cast<size_t>(k)].figures;
  const CurveMetricSummary metric = summarize_curve_metric(fig.curve_metric);
  ImGui::Separator();
  const std::string curve = short_curve_text(describe_chart_curve(fig.initial_curve));
  if (fig.i1 >= fig.i0) {
    ImGui::TextWrapped("piece %d: %s %s, rows i %d..%d, j %d..%d", k, curve.c_str(),
                       fig.automatic ? "(automatic)" : "(picked)", fig.i0, fig.i1, fig.j0, fig.j1);
  } else {  // a mesh piece: rings around its vertex path
    ImGui::TextWrapped("piece %d: %s %s, %d rings", k, curve.c_str(), fig.automatic ? "(automatic)" : "(picked)",
                       std::max(0, static_cast<int>(fig.curve_metric.size()) - 1));
    if (state.overlays.parallels)
      ImGui::TextWrapped("drawn: its initial curve (blue) and %d parallels (orange), the distance from it every "
                         "mean edge length",
                         state.overlays.parallel_levels);
  }
  ImGui::TextWrapped("Bennis' metric %s: max %.4g, mean %.4g", fig.metric.c_str(), metric.max, metric.mean);
  const DistortionSummary& d = fig.distortion;
  ImGui::TextWrapped("Azariadis: h %.4f  r %.4f  hp %.4f  hq %.4f", d.homogeneity, d.aspect_ratio, d.homogeneity_p,
                     d.homogeneity_q);
  ImGui::TextWrapped("%d triangles, %d flipped, edge error mean %.3g", d.triangles, d.flipped,
                     d.edge_length_error.mean);
  ImGui::TextWrapped("%d iterations%s, %.2f ms", fig.iterations, fig.converged ? "" : " (not converged)", fig.ms);
  if (!fig.dispersion.empty()) {
    char overlay[64];
    std::snprintf(overlay, sizeof overlay, "Dsp %.3g -> %.3g mm2", fig.dispersion.front(), fig.dispersion.back());
    ImGui::PlotLines("dispersion", dispersion_at, const_cast<std::vector<double>*>(&fig.dispersion),
                     static_cast<int>(fig.dispersion.size()), 0, overlay, FLT_MAX, FLT_MAX, ImVec2(0, 60));
  }
  for (const std::string& note : fig.notes) ImGui::TextWrapped("note: %s", note.c_str());
  const bool picked = k < static_cast<int>(state.pieces.specs.size()) && !fig.automatic;
  if (picked) {
    GrowOptions& g = state.pieces.specs[static_cast<size_t>(k)].grow;
    double t[2] = {g.threshold_left, g.threshold_right};
    const double lo = 0.0, hi = 0.5;
    if (ImGui::SliderScalarN("thresholds L/R", ImGuiDataType_Double, t, 2, &lo, &hi, "%.4f")) {
      g.threshold_left = t[0];
      g.threshold_right = t[1];
      request_flatten(state);  // live: the worker cancels the previous run
    }
    if (ImGui::Button("re-flatten")) request_flatten(state);
    ImGui::SameLine();
    if (ImGui::Button("delete")) {
      remove_piece(state.pieces, k);
      state.selected_piece = -1;
      request_flatten(state);
    }
  } else if (ImGui::Button("pin (edit its thresholds)")) {
    if (pin_piece(state.pieces, r.flat, k)) {
      // The pinned curve is flattened among the picked ones, i.e. at index specs.size() - 1.
      state.selected_piece = static_cast<int>(state.pieces.specs.size()) - 1;
      request_flatten(state);
    }
  }
}

// On a mesh file: how to draw a curve, and the curve being drawn with its buttons.
void draft_controls(AppState& state) {
  if (!state.use_mesh || !find_method(state.method).pieces || !find_method(state.method).meshes) return;
  if (state.draft.vertices.empty()) {
    ImGui::TextWrapped("Click points on the surface: they are joined by shortest edge paths. Click the last one "
                       "again (or Enter) to grow a piece around the curve, the first one to close it.");
    return;
  }
  const std::string text = short_curve_text(describe_mesh_curve(draft_mesh_curve(state.draft)));
  ImGui::TextWrapped("drawing %s", text.c_str());
  if (ImGui::Button("grow piece (Enter)")) finish_draft(state);
  ImGui::SameLine();
  if (ImGui::Button("drop (Esc)")) state.draft = DraftCurve{};
}

}  // namespace

void draw_pieces_panel(AppState& state) {
  draft_controls(state);
  if (!state.result || state.result->flat.charts.empty() || state.result->flat.charts[0].figures.metric.empty()) {
    if (!state.use_mesh || !find_method(state.method).pieces)
      ImGui::TextWrapped(state.result && state.result->source->grid
                             ? "Hover the surface and click an isoparametric: a piece grows around it up to the "
                               "thresholds. 'automatic placement' covers the rest."
                             : "Pieces grow around picked curves with geodesic or relax (and revolution on "
                               "built-in surfaces).");
    return;
  }
  const FlattenOutput& r = *state.result;
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders | ImGuiTableFlags_ScrollX |
                                ImGuiTableFlags_ScrollY |
                                ImGuiTableFlags_SizingFixedFit;  // wider than the sidebar: scrolls, never clips
  if (ImGui::BeginTable("pieces", 7, flags, ImVec2(0, 140))) {
    ImGui::TableSetupScrollFreeze(0, 1);
    for (const char* h : {"#", "curve", "C max", "C mean", "h", "r", "ms"}) ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (size_t k = 0; k < r.flat.charts.size(); ++k) {
      const ChartFigures& fig = r.flat.charts[k].figures;
      const CurveMetricSummary metric = summarize_curve_metric(fig.curve_metric);
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      char id[32];
      std::snprintf(id, sizeof id, "%zu%s", k, fig.automatic ? "" : "*");
      if (ImGui::Selectable(id, state.selected_piece == static_cast<int>(k), ImGuiSelectableFlags_SpanAllColumns))
        state.selected_piece = state.selected_piece == static_cast<int>(k) ? -1 : static_cast<int>(k);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(short_curve_text(describe_chart_curve(fig.initial_curve)).c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%.3g", metric.max);
      ImGui::TableNextColumn();
      ImGui::Text("%.3g", metric.mean);
      ImGui::TableNextColumn();
      ImGui::Text("%.3f", fig.distortion.homogeneity);
      ImGui::TableNextColumn();
      ImGui::Text("%.3f", fig.distortion.aspect_ratio);
      ImGui::TableNextColumn();
      ImGui::Text("%.2f", fig.ms);
    }
    ImGui::EndTable();
  }
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("* picked; select a row for its figures and thresholds");
  ImGui::PopStyleColor();
  if (state.selected_piece >= 0 && state.selected_piece < static_cast<int>(r.flat.charts.size()))
    piece_details(state, state.selected_piece);
}

}  // namespace unfurl::viewer
