// Saving from the viewer: the suggested names say what is saved (source and method) and never
// replace a file; a name the user typed is kept across results; the problems of a result reach the
// red note of the status line.
#include "export.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "flatten_job.h"

namespace unfurl::viewer {
namespace {

std::filesystem::path scratch() {
  const auto d = std::filesystem::temp_directory_path() / "unfurl_viewer_export_test";
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

void touch(const std::string& p) { std::ofstream(p) << "x"; }

TEST(ViewerExport, SuggestedNamesNameTheSourceAndMethodAndReplaceNothing) {
  const std::string dir = scratch().string();
  const std::string a = suggest_output_path("/data/scans/Head Scan.obj", "arap", ".gltf", dir);
  EXPECT_EQ(std::filesystem::path(a).filename(), "Head_Scan_arap.gltf");
  touch(a);
  const std::string b = suggest_output_path("/data/scans/Head Scan.obj", "arap", ".gltf", dir);
  EXPECT_EQ(std::filesystem::path(b).filename(), "Head_Scan_arap-2.gltf");
  touch(b);
  EXPECT_EQ(std::filesystem::path(next_free_path(b)).filename(), "Head_Scan_arap-3.gltf") << "counts on, not -2-2";
  EXPECT_EQ(std::filesystem::path(suggest_output_path("shoe-last", "relax", ".png", dir)).filename(),
            "shoe-last_relax.png");
}

TEST(ViewerExport, ATypedNameIsKeptAcrossResultsAndTheSuggestionFollowsOtherwise) {
  EXPECT_EQ(follow_suggestion("", "", "cone_geodesic.gltf"), "cone_geodesic.gltf");
  EXPECT_EQ(follow_suggestion("cone_geodesic.gltf", "cone_geodesic.gltf", "cone_relax.gltf"), "cone_relax.gltf");
  EXPECT_EQ(follow_suggestion("mine.glb", "cone_geodesic.gltf", "cone_relax.gltf"), "mine.glb");
}

TEST(ViewerExport, AResultWithAProblemCarriesItsRedNote) {
  FlattenInput in;
  in.surface = SurfaceSpec{"shoe-last", {}, 81, 41};
  in.method = "relax";
  in.options.relax.relaxation = RelaxOptions::Relaxation::Centroid;  // the paper's rule diverges here
  const FlattenOutput bad = run_flatten_job(in, nullptr);
  ASSERT_FALSE(bad.problems.empty());
  const std::vector<std::string> lines = problem_lines(bad);
  ASSERT_EQ(lines.size(), bad.problems.size() + 1);
  EXPECT_NE(lines[0].find("problem(s) in this result"), std::string::npos);
  in.options.relax.relaxation = RelaxOptions::Relaxation::Energy;
  const FlattenOutput good = run_flatten_job(in, nullptr);
  EXPECT_TRUE(good.problems.empty());
  EXPECT_TRUE(problem_lines(good).empty());
}

}  // namespace
}  // namespace unfurl::viewer
