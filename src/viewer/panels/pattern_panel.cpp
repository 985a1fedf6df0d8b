#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "../pattern_view.h"
#include "core/pattern/seam_tolerance.h"
#include "panels.h"

namespace unfurl::viewer {

namespace {

const ImVec4 kRed(0.9f, 0.2f, 0.2f, 1.0f);

// `path` with its extension replaced by `ext` (".svg").
std::string with_extension(const std::string& path, const char* ext) {
  std::filesystem::path p(path.empty() ? std::string("pattern") : path);
  p.replace_extension(ext);
  return p.string();
}

void write(AppState& state, const std::string& path) {
  PatternView& v = state.pattern;
  try {
    update_pattern(state);  // the settings of this frame
    export_pattern(state, path);
    v.export_error.clear();
    v.export_status = "wrote " + path;
  } catch (const std::exception& e) {
    v.export_error = e.what();
    v.export_status.clear();
  }
}

// A number field that keeps its value unless the new one is at least (or above) `lo`.
void number(const char* label, double& value, double lo, bool strict, const char* format) {
  double v = value;
  if (ImGui::InputDouble(label, &v, 0, 0, format, ImGuiInputTextFlags_EnterReturnsTrue) && std::isfinite(v) &&
      (strict ? v > lo : v >= lo))
    value = v;
}

void seam_table(const Pattern& p) {
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders | ImGuiTableFlags_ScrollX |
                                ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("seams", 5, flags, ImVec2(0, 120))) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  for (const char* h : {"A / B", "A mm", "B mm", "3D mm", "A-B"}) ImGui::TableSetupColumn(h);
  ImGui::TableHeadersRow();
  for (const PatternSeam& s : p.seams) {
    const bool over = seam_over_tolerance(s);
    if (over) ImGui::PushStyleColor(ImGuiCol_Text, kRed);
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::Text("%s / %s", p.pieces[static_cast<size_t>(s.side[0].piece)].name.c_str(),
                p.pieces[static_cast<size_t>(s.side[1].piece)].name.c_str());
    ImGui::TableNextColumn();
    ImGui::Text("%.1f", s.side[0].flat_length);
    ImGui::TableNextColumn();
    ImGui::Text("%.1f", s.side[1].flat_length);
    ImGui::TableNextColumn();
    ImGui::Text("%.1f", s.length_3d);
    ImGui::TableNextColumn();
    ImGui::Text("%.2f", s.side[0].flat_length - s.side[1].flat_length);
    if (over) ImGui::PopStyleColor();
  }
  ImGui::EndTable();
}

}  // namespace

void draw_pattern_panel(AppState& state) {
  state.pattern_wanted = true;  // the panel shows the pattern: make it in every view
  PatternSettings& s = state.pattern_settings;
  PatternView& v = state.pattern;
  number("allowance mm", s.allowance_mm, 0, false, "%.1f");
  number("notch spacing mm", s.notch_spacing_mm, 0, true, "%.1f");
  bool grain = s.grain_deg.has_value();
  if (ImGui::Checkbox("grain angle", &grain)) s.grain_deg = grain ? std::optional(0.0) : std::nullopt;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("off: the initial curve's direction, else the principal axis");
  if (s.grain_deg) {
    ImGui::SameLine();
    double g = *s.grain_deg;
    ImGui::SetNextItemWidth(-1);
    if (ImGui::InputDouble("##grain", &g, 0, 0, "%.1f deg", ImGuiInputTextFlags_EnterReturnsTrue) && std::isfinite(g))
      s.grain_deg = g;
  }
  bool nest = s.sheet_width_mm.has_value();
  if (ImGui::Checkbox("nest on a sheet", &nest)) s.sheet_width_mm = nest ? std::optional(1000.0) : std::nullopt;
  if (s.sheet_width_mm) {
    number("sheet width mm", *s.sheet_width_mm, 0, true, "%.1f");
    number("spacing mm", s.spacing_mm, 0, false, "%.1f");
    ImGui::Checkbox("mirror pieces", &s.mirror_pieces);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("pieces may also be laid mirrored (material without a face side), where that makes the sheet shorter");
  }
  int page = !s.page ? 0 : (*s.page == PaperSize::a4 ? 1 : 2);
  if (ImGui::Combo("PDF pages", &page, "one page\0A4\0Letter\0"))
    s.page = page == 0 ? std::nullopt : std::optional(page == 1 ? PaperSize::a4 : PaperSize::letter);

  if (!v.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kRed);
    ImGui::TextWrapped("%s", v.error.c_str());
    ImGui::PopStyleColor();
  }
  if (v.pattern) {
    ImGui::TextWrapped("%d pieces, %d seams", static_cast<int>(v.pattern->pieces.size()),
                       static_cast<int>(v.pattern->seams.size()));
    if (v.layout && v.layout->nest)
      ImGui::TextWrapped("sheet %.0f x %.1f mm, %.1f%% used, %d mirrored", v.layout->nest->sheet_width_mm,
                         v.layout->nest->sheet_length_mm, v.layout->nest->used_percent,
                         static_cast<int>(std::count_if(v.layout->nest->placements.begin(), v.layout->nest->placements.end(),
                                                        [](const ChartPlacement& at) { return at.mirror; })));
    if (!v.pattern->seams.empty()) {
      seam_table(*v.pattern);
      ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
      ImGui::TextWrapped("red: sides over 0.2 mm apart or 0.5%% off the 3D length");
      ImGui::PopStyleColor();
    }
  }

  // The file: its name, and a button per format (the extension follows the button).
  std::array<char, 1024> buf{};
  std::strncpy(buf.data(), v.path.c_str(), buf.size() - 1);
  ImGui::SetNextItemWidth(-1);
  ImGui::InputText("##pattern_file", buf.data(), buf.size());
  v.path = buf.data();
  for (const char* ext : {".svg", ".pdf", ".dxf"}) {
    if (ext[1] != 's') ImGui::SameLine();
    const std::string label = std::string("export ") + (ext[1] == 's' ? "SVG" : ext[1] == 'p' ? "PDF" : "DXF");
    if (ImGui::Button(label.c_str())) {
      const std::string path = with_extension(v.path, ext);
      v.path = path;
      std::error_code ec;
      if (std::filesystem::exists(path, ec)) {
        v.confirm = path;
      } else {
        write(state, path);
      }
    }
  }
  if (!v.confirm.empty()) {
    ImGui::TextWrapped("%s exists.", v.confirm.c_str());
    if (ImGui::Button("overwrite##pattern")) {
      write(state, v.confirm);
      v.confirm.clear();
    }
    ImGui::SameLine();
    if (ImGui::Button("keep it##pattern")) v.confirm.clear();
  }
  if (!v.export_error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kRed);
    ImGui::TextWrapped("%s", v.export_error.c_str());
    ImGui::PopStyleColor();
  } else if (!v.export_status.empty()) {
    ImGui::TextWrapped("%s", v.export_status.c_str());
  }
}

}  // namespace unfurl::viewer
