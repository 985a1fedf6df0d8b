#include "pattern_view.h"

#include <exception>

#include "cli/parse/output_file.h"
#include "core/error.h"
#include "core/pattern/pattern_file.h"
#include "core/pattern/pattern_marks.h"
#include "core/pattern/seam_tolerance.h"

namespace unfurl::viewer {

PatternOptions PatternSettings::pattern_options() const {
  PatternOptions o;
  o.allowance_mm = allowance_mm;
  o.grain_deg = grain_deg;
  o.notch_spacing_mm = notch_spacing_mm;
  return o;
}

PatternLayoutOptions PatternSettings::layout_options() const {
  PatternLayoutOptions o;
  o.allowance_mm = allowance_mm;
  o.miter_limit = PatternOptions{}.miter_limit;
  o.grain_deg = grain_deg;
  o.sheet_width_mm = sheet_width_mm;
  o.spacing_mm = spacing_mm;
  o.mirror_pieces = mirror_pieces;
  return o;
}

PageOptions PatternSettings::page_options() const {
  PageOptions p;
  p.paper = page;
  return p;
}

namespace {

std::vector<render::Segment3> lifted(const std::vector<Segment2>& segs) {
  std::vector<render::Segment3> out;
  out.reserve(segs.size());
  for (const Segment2& s : segs)
    out.push_back({Eigen::Vector3d(s[0].x(), s[0].y(), 0.0), Eigen::Vector3d(s[1].x(), s[1].y(), 0.0)});
  return out;
}

// The placed UVs' box of the layout's charts.
Eigen::AlignedBox2d layout_box(const Flattening& f) {
  Eigen::AlignedBox2d b;
  for (const Chart& c : f.charts) {
    if (c.mesh.UV.rows() == 0) continue;
    const MatrixX2d P = c.placement.apply(c.mesh.UV);
    b.extend(Eigen::AlignedBox2d(P.colwise().minCoeff().transpose(), P.colwise().maxCoeff().transpose()));
  }
  return b;
}

}  // namespace

bool update_pattern(AppState& state) {
  PatternView& v = state.pattern;
  const long long serial = state.result ? state.result_serial : -1;
  if (v.result == serial && v.made_with == state.pattern_settings) return false;
  v.result = serial;
  v.made_with = state.pattern_settings;
  v.layout.reset();
  v.pattern.reset();
  v.error.clear();
  if (!state.result) return true;
  try {
    v.layout = pattern_layout(state.result->flat, v.made_with.layout_options());
    v.pattern = make_pattern(v.layout->flat, v.made_with.pattern_options());
  } catch (const std::exception& e) {
    v.layout.reset();
    v.error = e.what();
  }
  return true;
}

void prepare_pattern_lines(AppState& state) {
  PatternView& v = state.pattern;
  render::Scene& s = state.scene;
  const bool want = s.mode == render::ViewMode::pattern || state.pattern_wanted;
  if (want) {
    const Eigen::AlignedBox2d before = v.layout ? layout_box(v.layout->flat) : Eigen::AlignedBox2d();  // empty: none
    if (update_pattern(state)) {
      v.grain.reset();
      v.notches.reset();
      v.cut.reset();
      if (v.pattern) {
        const PatternMarks m = pattern_marks(*v.pattern);
        v.grain.emplace(lifted(m.grain));
        v.notches.emplace(lifted(m.notches));
        if (!m.cut.empty()) v.cut.emplace(lifted(m.cut));
        const Eigen::AlignedBox2d box = layout_box(v.layout->flat);
        const bool moved = before.isEmpty() || !before.min().isApprox(box.min()) || !before.max().isApprox(box.max());
        const render::RenderTarget& t = state.layout.target;
        if (moved && s.mode == render::ViewMode::pattern && t.width > 0 && t.height > 0 && !box.isEmpty())
          s.pattern_camera = render::frame_pattern(s, box, t.width, t.height, 0.06);
      }
    }
  }
  s.pattern_overlays.clear();
  const render::LineStyle& ls = s.lines;
  if (v.cut) s.pattern_overlays.push_back({&*v.cut, ls.cut_color, ls.cut_width});
  if (v.grain) s.pattern_overlays.push_back({&*v.grain, ls.grain_color, ls.grain_width});
  if (v.notches) s.pattern_overlays.push_back({&*v.notches, ls.notch_color, ls.notch_width});
}

void export_pattern(const AppState& state, const std::string& path) {
  const PatternView& v = state.pattern;
  if (!v.pattern)
    throw InvalidInput(error_message(path, v.error.empty() ? "no pattern to write (no result yet)" : v.error));
  cli::OutputSet out;
  out.declare("pattern", path, cli::OutputKind::pattern);
  out.write(path, pattern_file_bytes(*v.pattern, path, v.made_with.page_options()));
  out.commit();
}

std::vector<std::string> seam_lines(const AppState& state) {
  std::vector<std::string> out;
  if (!state.pattern.pattern) return out;
  const Pattern& p = *state.pattern.pattern;
  for (const PatternSeam& s : p.seams) out.push_back(seam_text(p, s) + (seam_over_tolerance(s) ? "  OVER" : ""));
  return out;
}

}  // namespace unfurl::viewer
