#pragma once
/// Golden-image comparison for the renderer tests (DESIGN.md, convention 9).
/// Goldens live in tests/golden/<name>.png, rendered by llvmpipe; tests/golden/RENDERER.txt records
/// the GL_RENDERER and GL_VERSION they were made with. Regenerate all of them with
///   cmake --build build --target update_goldens
/// (which runs unfurl_render_tests --gtest_filter='Golden*' with UNFURL_UPDATE_GOLDENS=1).
/// On a mismatch, actual.png, expected.png and diff.png are written to
/// <build>/tests/render/golden_out/<name>/.
#include <string>

#include "render/image.h"

namespace unfurl::render::test {

/// How far an image may drift from its golden: a pixel "differs" when any channel differs by more than
/// max_channel_diff; the comparison passes when at most max_fraction of the pixels differ.
struct GoldenTolerance {
  int max_channel_diff = 8;
  double max_fraction = 0.002;
};

/// The tolerances of the golden tests (tests/golden/README.md gives each golden's). llvmpipe renders
/// every golden byte for byte (largest difference 0, measured), so they allow a drift of a few levels
/// and at most 0.002% of the pixels beyond it (1 pixel of 256 x 256): a seam drawn 30% short (about
/// 230 pixels) or one wrong digit of a legend (3 pixels or more at text scale 1) fails
/// (golden_breakage_test.cpp).
inline constexpr GoldenTolerance kShadedTolerance{4, 0.00002};  ///< 3D shaded views
inline constexpr GoldenTolerance kFlatTolerance{2, 0.00002};    ///< unlit 2D patterns and HUD

/// Outcome of a comparison, for the test's message.
struct GoldenResult {
  bool passed = false;
  bool updated = false;    ///< UNFURL_UPDATE_GOLDENS=1: the golden was (re)written instead
  int largest_diff = 0;    ///< largest channel difference seen
  double fraction = 0.0;   ///< share of pixels differing by more than the tolerance
  long long changed = 0;   ///< pixels differing at all
  double mean_diff = 0.0;  ///< mean over the pixels of their largest channel difference
  std::string message;     ///< what happened, with paths
};

/// Empty when goldens apply to the current context, else the reason to skip (GL_RENDERER is not
/// llvmpipe). Needs a current context.
std::string golden_skip_reason();

/// Compares `actual` to tests/golden/<name>.png with `tol` (or writes the golden when
/// UNFURL_UPDATE_GOLDENS=1, recording the renderer in tests/golden/RENDERER.txt).
GoldenResult compare_to_golden(const Image& actual, const std::string& name, const GoldenTolerance& tol);

/// Compares `actual` with `expected` under `tol`; on failure (or a size mismatch) writes actual.png,
/// expected.png and diff.png (beyond tolerance: red to yellow with the size of the difference;
/// within it: green tint; equal: dark grey) into `out_dir`.
GoldenResult compare_images(const Image& actual, const Image& expected, const GoldenTolerance& tol,
                            const std::string& out_dir);

/// Directory for a test's output files under the build tree (created).
std::string test_output_dir(const std::string& name);

}  // namespace unfurl::render::test
