#pragma once
/// The curve tool driven from the command line (--curve-tool with --click, --close-curve,
/// --cut-curves, --save-curves): what a scripted run does at each click and prints at the end, for
/// the tests under Xvfb. No GL, no ImGui.
#include <array>
#include <string>

#include "app_state.h"
#include "viewer_options.h"

namespace unfurl::viewer {

/// The curve tool's settings from the command line (--curve-tool, --max-deviation, --balance,
/// --monotone, --free, --cuts).
void configure_curve_tool(AppState& state, const ViewerOptions& opt);

/// A scripted click at window position `at` with the curve tool on: adds the surface point under it
/// (printing "curve point X,Y: (x, y, z) on <vertex|edge|face> ..."); after the last one closes the
/// curve (--close-curve) or ends it, then cuts along the tool's curves (--cut-curves). False with
/// the reason in state.curve_tool.error.
bool scripted_curve_click(AppState& state, const std::array<double, 2>& at, bool last, const ViewerOptions& opt);

/// The lines a scripted run prints about the curve tool at the end: one per curve ("curve K (name):
/// closed, P picks, jagged N points, smoothed M points in S steps of W sweeps (stop), deviation X of D
/// mm, turning A -> B rad, rose in K of S steps"), how long the last smoothing took (with the balance
/// and ", monotone" or ", free" when on), and the cut of the shown result.
std::string curve_tool_report(const AppState& state);

}  // namespace unfurl::viewer
