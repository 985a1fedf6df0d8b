// The pattern in the viewer (pattern_view.h, issue 15 part 4), in an offscreen OSMesa context: made
// as `unfurl flatten --pattern` makes it, remade only when the result or the settings change, shown
// in its own layout with its marks while the mesh keeps the flattening's, and written by the
// command line's writers; a result that makes no pattern says why.
#include "pattern_view.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/pattern/allowance_layout.h"
#include "core/pattern/pattern_dxf.h"
#include "core/pattern/pattern_marks.h"
#include "core/pattern/seam_tolerance.h"
#include "render/osmesa_context.h"

namespace unfurl::viewer {
namespace {

void apply_next(AppState& state) {
  while (!apply_worker_result(state, 800, 500)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(PatternView, IsTheCommandLinesPatternShownInItsOwnLayout) {
  render::OsmesaContext gl(64, 64);
  AppState state;
  state.surface = SurfaceSpec{"sphere", {}, 33, 17};
  state.method = "geodesic";
  request_flatten(state);
  apply_next(state);
  ASSERT_TRUE(state.result);
  const Flattening& f = state.result->flat;
  ASSERT_GE(f.charts.size(), 2u);

  EXPECT_TRUE(update_pattern(state));
  EXPECT_FALSE(update_pattern(state));  // nothing changed: not remade
  ASSERT_TRUE(state.pattern.pattern) << state.pattern.error;
  EXPECT_EQ(state.pattern.pattern->pieces.size(), f.charts.size());

  // An allowance: the pattern is laid apart for its cut lines, the flattening keeps its layout.
  const std::vector<ChartPlacement> own = [&] {
    std::vector<ChartPlacement> p;
    for (const Chart& c : f.charts) p.push_back(c.placement);
    return p;
  }();
  state.pattern_settings.allowance_mm = 5;
  state.pattern_settings.notch_spacing_mm = 30;
  state.scene.mode = render::ViewMode::pattern;
  prepare_scene(state);  // remakes the pattern and its lines
  ASSERT_TRUE(state.pattern.pattern) << state.pattern.error;
  const std::vector<ChartPlacement> room = allowance_layout(f, 5);
  for (size_t k = 0; k < f.charts.size(); ++k) {
    EXPECT_EQ(state.pattern.layout->flat.charts[k].placement.translation, room[k].translation);
    EXPECT_EQ(f.charts[k].placement.translation, own[k].translation);  // the mesh's UVs as they were
  }
  EXPECT_TRUE(state.pattern.pattern->overlapping_cuts.empty());
  // The pattern view draws each chart where the pattern lays it, with the pattern's marks.
  ASSERT_EQ(state.scene.flat.size(), f.charts.size());
  for (const render::PlacedMesh& m : state.scene.flat)
    EXPECT_EQ(m.uv_offset, room[static_cast<size_t>(m.piece)].translation);
  const PatternMarks marks = pattern_marks(*state.pattern.pattern);
  ASSERT_EQ(state.scene.pattern_overlays.size(), 3u);  // cut lines, grain lines, notches
  EXPECT_EQ(state.scene.pattern_overlays[0].lines->num_segments(), static_cast<int>(marks.cut.size()));
  EXPECT_EQ(state.scene.pattern_overlays[1].lines->num_segments(), static_cast<int>(marks.grain.size()));
  EXPECT_EQ(state.scene.pattern_overlays[2].lines->num_segments(), static_cast<int>(marks.notches.size()));
  EXPECT_EQ(state.scene.pattern_overlays[2].color, state.scene.lines.notch_color);
  // Other views show the flattening's own layout and no marks.
  state.scene.mode = render::ViewMode::flat;
  prepare_scene(state);
  for (const render::PlacedMesh& m : state.scene.flat)
    EXPECT_EQ(m.uv_offset, own[static_cast<size_t>(m.piece)].translation);

  // The seam table's lines: one per seam, marked where the sides miss the goal.
  const std::vector<std::string> lines = seam_lines(state);
  ASSERT_EQ(lines.size(), state.pattern.pattern->seams.size());
  for (size_t s = 0; s < lines.size(); ++s)
    EXPECT_EQ(lines[s].ends_with("  OVER"), seam_over_tolerance(state.pattern.pattern->seams[s])) << lines[s];

  // Export: the DXF of pattern_dxf; another extension refused, nothing written.
  const std::string dir = std::filesystem::temp_directory_path() / "unfurl_pattern_view_test";
  std::filesystem::create_directories(dir);
  export_pattern(state, dir + "/p.dxf");
  EXPECT_EQ(slurp(dir + "/p.dxf"), pattern_dxf(*state.pattern.pattern));
  EXPECT_THROW(export_pattern(state, dir + "/p.png"), std::exception);
  EXPECT_FALSE(std::filesystem::exists(dir + "/p.png"));

  // A sheet narrower than a piece: no pattern, its reason, and an export that says it.
  state.pattern_settings.sheet_width_mm = 20;
  EXPECT_TRUE(update_pattern(state));
  EXPECT_FALSE(state.pattern.pattern);
  EXPECT_NE(state.pattern.error.find("more than the sheet's 20.0 mm"), std::string::npos) << state.pattern.error;
  try {
    export_pattern(state, dir + "/q.svg");
    ADD_FAILURE() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("more than the sheet's"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/q.svg"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace unfurl::viewer
