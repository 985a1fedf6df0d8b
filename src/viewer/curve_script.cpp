#include "curve_script.h"

#include <cstdio>

#include "curve_actions.h"

namespace unfurl::viewer {

namespace {

std::string point_text(const SurfacePoint& p) {
  char line[120];
  switch (p.kind) {
    case SurfacePoint::Kind::Vertex:
      std::snprintf(line, sizeof line, "vertex %d", p.v0);
      break;
    case SurfacePoint::Kind::Edge:
      std::snprintf(line, sizeof line, "edge %d-%d at %.4f", p.v0, p.v1, p.t);
      break;
    case SurfacePoint::Kind::Face:
      std::snprintf(line, sizeof line, "face %d", p.face);
      break;
  }
  return line;
}

}  // namespace

void configure_curve_tool(AppState& state, const ViewerOptions& opt) {
  CurveTool& tool = state.curve_tool;
  tool.active = opt.curve_tool;
  tool.mesh_path = opt.mesh_path;
  if (opt.max_deviation) tool.smoothing.max_deviation = *opt.max_deviation;
  if (opt.balance) tool.smoothing.balance = *opt.balance;
  if (opt.monotone) tool.smoothing.monotone = true;
  if (opt.free) tool.smoothing.free = true;
  if (!opt.cuts_path.empty()) tool.path = opt.cuts_path;  // the panel's file box starts at the file
  if (!opt.save_curves.empty()) tool.path = opt.save_curves;
  if (opt.cuts) {
    state.cuts = opt.cuts;
    state.cuts_name = opt.cuts_path;
  }
}

bool scripted_curve_click(AppState& state, const std::array<double, 2>& at, bool last, const ViewerOptions& opt) {
  if (!click_curve_point(state, at[0], at[1])) return false;
  const ToolCurve& c = state.curve_tool.curves[static_cast<size_t>(state.curve_tool.current)];
  const Eigen::Vector3d x = position(*state.uploaded_source->curve_mesh(), c.picks.back());
  std::printf("curve point %g,%g: (%.6f, %.6f, %.6f) on %s\n", at[0], at[1], x.x(), x.y(), x.z(),
              point_text(c.picks.back()).c_str());
  if (!last) return true;
  if (opt.close_curve) {
    if (!close_curve(state.curve_tool, *state.source_graph)) return false;
  } else {
    finish_curve(state.curve_tool);
  }
  return !opt.cut_curves || cut_along_tool_curves(state);
}

std::string curve_tool_report(const AppState& state) {
  const CurveTool& tool = state.curve_tool;
  std::string out;
  char line[400];
  for (size_t k = 0; k < tool.curves.size(); ++k) {
    const ToolCurve& c = tool.curves[k];
    std::snprintf(line, sizeof line, "curve %zu (%s): %s, %zu picks, jagged %zu points", k, c.name.c_str(),
                  c.closed ? "closed" : "open", c.picks.size(), c.jagged.points.size());
    out += line;
    if (c.smoothed) {
      const SmoothCurveResult& r = *c.smoothed;
      std::snprintf(
          line, sizeof line,
          ", smoothed %zu points in %d steps of %d sweeps (%s), deviation %.4g of %.4g mm, turning %.4g -> %.4g "
          "rad, rose in %d of %d steps",
          r.curve.points.size(), r.iterations, r.sweeps, smooth_stop_name(r.stop), r.max_deviation,
          tool.smoothing.max_deviation, r.turning_before, r.turning_after, turning_rises(r), r.iterations);
      out += line;
    } else {
      out += c.smooth ? ", not smoothed" : ", cut as loaded";
    }
    out += "\n";
  }
  if (tool.smoothed_count > 0) {
    std::snprintf(line, sizeof line, "curve tool: last smoothing %d curve(s) in %.2f ms (balance %.3g%s)\n",
                  tool.smoothed_count, tool.smooth_ms, tool.smoothing.balance,
                  tool.smoothing.monotone ? ", monotone"
                  : tool.smoothing.free   ? ", free"
                                          : "");
    out += line;
  }
  if (!tool.error.empty()) out += "curve tool error: " + tool.error + "\n";
  if (state.result && state.result->cut) out += describe_cut(*state.result) + "\n";
  return out;
}

}  // namespace unfurl::viewer
