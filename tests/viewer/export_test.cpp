// Saving from the viewer: the suggested names say what is saved (source and method) and never
// replace a file; a name the user typed is kept across results; the problems of a result reach the
// red note of the status line.
#include "export.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "cli/parse/usage_error.h"
#include "core/error.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/io/mesh_file.h"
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

std::string contents(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}

// A square of two triangles with its own UVs, as a one-chart result.
Flattening square_result() {
  TriMesh m;
  m.V = MatrixX3d(4, 3);
  m.V << 0, 0, 0, 10, 0, 0, 10, 10, 0, 0, 10, 0;
  m.F = MatrixX3i(2, 3);
  m.F << 0, 1, 2, 0, 2, 3;
  m.UV = m.V.leftCols<2>();
  m.FUV = m.F;
  return single_chart_flattening("catmull", m, true);
}

// Only the target (and files that were there) in the directory: no temporary left behind.
std::vector<std::string> names_in(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ViewerExport, SavesAreCompleteOrLeaveTheOldFileAlone) {
  const auto dir = scratch();
  const Flattening flat = square_result();
  const std::string gltf = (dir / "piece.gltf").string();
  std::ofstream(gltf) << "old";
  export_flattening(flat, gltf);  // replaces the old file with a whole glTF
  const TriMesh back = read_mesh(gltf);
  EXPECT_EQ(back.num_faces(), 2);
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"piece.gltf"});
  // Refused before anything is written: an extension no writer produces, a missing directory, an
  // empty result. The file already there is unchanged.
  const std::string kept = contents(gltf);
  EXPECT_THROW(export_flattening(flat, (dir / "piece.jpg").string()), cli::UsageError);
  EXPECT_THROW(export_flattening(flat, (dir / "no_such_dir" / "piece.gltf").string()), IoError);
  EXPECT_THROW(export_flattening(Flattening{}, gltf), InvalidInput);
  EXPECT_EQ(contents(gltf), kept);
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"piece.gltf"});

  render::Image shot(6, 4, {10, 20, 30, 255});
  const std::string png = (dir / "shot.png").string();
  save_screenshot(shot, png);
  const render::Image read = render::read_png(png);
  EXPECT_EQ(read.width, 6);
  EXPECT_EQ(read.at(5, 3), (render::Rgba8{10, 20, 30, 255}));
  EXPECT_THROW(save_screenshot(shot, (dir / "shot.jpg").string()), cli::UsageError);
  EXPECT_THROW(save_screenshot(render::Image{}, png), InvalidInput);
  EXPECT_EQ(render::read_png(png).width, 6);  // the failed save left the good one
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"piece.gltf", "shot.png"}));
}

TEST(ViewerExport, GltfCarriesTheTextureShownAndTheChosenLayout) {
  const auto dir = scratch();
  const Flattening flat = square_result();
  render::TextureStyle shown;
  shown.kind = render::TextureKind::checker;
  shown.square = 5;
  // The checker shown: two squares a tile, the surface only.
  const GltfChoice checker = shown_gltf_choice(shown, "ignored.png", GltfLayout::surface);
  EXPECT_TRUE(checker.image_path.empty());
  EXPECT_EQ(gltf_choice_line(checker), "glTF texture: checker of 5 mm squares (3d)");
  const std::string a = (dir / "a.gltf").string();
  export_flattening(flat, a, checker);
  const nlohmann::json ja = nlohmann::json::parse(contents(a));
  EXPECT_DOUBLE_EQ(ja["asset"]["extras"]["unfurl_texcoord_0_mm"].get<double>(), 10.0);
  EXPECT_EQ(ja["scenes"].size(), 1u);
  // Stripes have no glTF counterpart: the checker of the same square stands in.
  shown.kind = render::TextureKind::stripes;
  EXPECT_TRUE(shown_gltf_choice(shown, "tile.png", GltfLayout::surface).image_path.empty());
  // The image shown: that file, one tile a square, and both scenes when asked.
  render::Image tile(4, 4, {200, 30, 30, 255});
  const std::string png = (dir / "tile.png").string();
  save_screenshot(tile, png);
  shown.kind = render::TextureKind::image;
  shown.square = 40;
  const GltfChoice image = shown_gltf_choice(shown, png, GltfLayout::both);
  EXPECT_EQ(gltf_choice_line(image), "glTF texture: tile.png over 40 mm (both)");
  const std::string b = (dir / "b.gltf").string();
  export_flattening(flat, b, image);
  const nlohmann::json jb = nlohmann::json::parse(contents(b));
  EXPECT_DOUBLE_EQ(jb["asset"]["extras"]["unfurl_texcoord_0_mm"].get<double>(), 40.0);
  ASSERT_EQ(jb["scenes"].size(), 2u);
  EXPECT_EQ(jb["scenes"][1]["name"], "pattern");
  bool found = false;
  for (const auto& im : jb["images"])
    if (im.value("name", "") == "tile.png") {
      found = true;
      EXPECT_EQ(im["mimeType"], "image/png");
      const auto& view = jb["bufferViews"][im["bufferView"].get<std::size_t>()];
      EXPECT_EQ(view["byteLength"].get<std::uintmax_t>(), std::filesystem::file_size(png));
    }
  EXPECT_TRUE(found) << "the shown image is not in the file";
  // An image file that is no PNG/JPEG, or none: refused naming it, the old export unchanged.
  const std::string kept = contents(b);
  const std::string fake = (dir / "fake.png").string();
  std::ofstream(fake) << "not an image";
  GltfChoice bad = image;
  bad.image_path = fake;
  EXPECT_THROW(export_flattening(flat, b, bad), InvalidInput);
  bad.image_path = (dir / "missing.png").string();
  EXPECT_THROW(export_flattening(flat, b, bad), IoError);
  EXPECT_EQ(contents(b), kept);
}

}  // namespace
}  // namespace unfurl::viewer
