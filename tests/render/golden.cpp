#include "golden.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "render/gl_context.h"

namespace fs = std::filesystem;

namespace unfurl::render::test {

namespace {

bool update_requested() {
  const char* v = std::getenv("UNFURL_UPDATE_GOLDENS");
  return v && std::string(v) == "1";
}

fs::path golden_dir() { return fs::path(UNFURL_SOURCE_DIR) / "tests" / "golden"; }

std::string renderer_key() {
  const GlInfo info = gl_info();
  return info.renderer + "\n" + info.version + "\n";
}

}  // namespace

std::string test_output_dir(const std::string& name) {
  const fs::path p = fs::path(UNFURL_TEST_OUTPUT_DIR) / name;
  fs::create_directories(p);
  return p.string();
}

std::string golden_skip_reason() {
  const std::string renderer = gl_info().renderer;
  if (renderer.rfind("llvmpipe", 0) == 0) return {};
  return "golden images are keyed to Mesa llvmpipe (tests/golden/RENDERER.txt); GL_RENDERER is '" + renderer + "'";
}

GoldenResult compare_images(const Image& actual, const Image& expected, const GoldenTolerance& tol,
                            const std::string& out_dir) {
  GoldenResult result;
  const fs::path out(out_dir);
  fs::create_directories(out);
  const auto write_failure_files = [&](const Image* diff) {
    write_png(actual, (out / "actual.png").string());
    if (!expected.empty()) write_png(expected, (out / "expected.png").string());
    if (diff) write_png(*diff, (out / "diff.png").string());
  };
  if (expected.width != actual.width || expected.height != actual.height) {
    write_failure_files(nullptr);
    result.message = "size " + std::to_string(actual.width) + "x" + std::to_string(actual.height) + " but expected " +
                     std::to_string(expected.width) + "x" + std::to_string(expected.height) + "; wrote " +
                     (out / "actual.png").string();
    return result;
  }
  Image diff(actual.width, actual.height, {0, 0, 0, 255});
  long long differing = 0;
  double sum = 0.0;
  for (int y = 0; y < actual.height; ++y) {
    for (int x = 0; x < actual.width; ++x) {
      const Rgba8 a = actual.at(x, y), e = expected.at(x, y);
      int d = 0;
      for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(a[c]) - int(e[c])));
      result.largest_diff = std::max(result.largest_diff, d);
      sum += d;
      result.changed += d > 0 ? 1 : 0;
      const auto grey = static_cast<std::uint8_t>((int(e[0]) + int(e[1]) + int(e[2])) / 12);
      if (d > tol.max_channel_diff) {
        ++differing;
        diff.set(x, y, {255, static_cast<std::uint8_t>(std::min(255, d)), 0, 255});
      } else if (d > 0) {
        diff.set(x, y, {grey, static_cast<std::uint8_t>(grey + 60), grey, 255});
      } else {
        diff.set(x, y, {grey, grey, grey, 255});
      }
    }
  }
  const double pixels = static_cast<double>(actual.width) * actual.height;
  result.fraction = static_cast<double>(differing) / pixels;
  result.mean_diff = sum / pixels;
  std::ostringstream msg;
  msg << differing << " pixels (" << 100.0 * result.fraction << "%) differ by more than " << tol.max_channel_diff
      << " (allowed " << 100.0 * tol.max_fraction << "%), largest difference " << result.largest_diff << ", "
      << result.changed << " pixels changed at all, mean difference " << result.mean_diff;
  result.passed = result.fraction <= tol.max_fraction;
  if (!result.passed) {
    write_failure_files(&diff);
    msg << "; wrote actual.png, expected.png and diff.png (red = beyond tolerance) to " << out.string();
  }
  result.message = msg.str();
  return result;
}

GoldenResult compare_to_golden(const Image& actual, const std::string& name, const GoldenTolerance& tol) {
  const fs::path golden = golden_dir() / (name + ".png");
  if (update_requested()) {
    write_png(actual, golden.string());
    std::ofstream(golden_dir() / "RENDERER.txt") << renderer_key();
    GoldenResult result;
    result.passed = true;
    result.updated = true;
    result.message = "updated " + golden.string();
    return result;
  }
  const std::string out = test_output_dir("golden_out/" + name);
  const std::string regenerate = " (if the change is intended: cmake --build <build> --target update_goldens)";
  if (!fs::exists(golden)) {
    write_png(actual, out + "/actual.png");
    GoldenResult result;
    result.message = name + ": no golden " + golden.string() + "; wrote " + out + "/actual.png" + regenerate;
    return result;
  }
  GoldenResult result = compare_images(actual, read_png(golden.string()), tol, out);
  result.message = name + ": " + result.message;
  std::ifstream key_file(golden_dir() / "RENDERER.txt");
  std::stringstream key;
  key << key_file.rdbuf();
  if (key.str() != renderer_key()) result.message += "; note: the goldens were made with '" + key.str() + "'";
  if (!result.passed) result.message += regenerate;
  return result;
}

}  // namespace unfurl::render::test
