#include "render/image.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "golden.h"

namespace unfurl::render {
namespace {

TEST(Image, PngRoundTripKeepsEveryPixelAndRowOrder) {
  Image image(7, 3, {0, 0, 0, 255});
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 7; ++x)
      image.set(x, y, {static_cast<std::uint8_t>(30 * x), static_cast<std::uint8_t>(80 * y), 7, 200});
  const std::string path = test::test_output_dir("image") + "/roundtrip.png";
  write_png(image, path);
  const Image back = read_png(path);
  ASSERT_EQ(back.width, 7);
  ASSERT_EQ(back.height, 3);
  EXPECT_EQ(back.rgba, image.rgba);
  EXPECT_EQ(back.at(6, 2), (Rgba8{180, 160, 7, 200}));
}

TEST(Image, ReadingAMissingFileNamesIt) {
  const std::string path = "/nonexistent/dir/missing_texture.png";
  try {
    read_png(path);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(Image, ReadingAFileThatIsNotAnImageNamesItAndTheReason) {
  const std::string path = test::test_output_dir("image") + "/not_an_image.png";
  std::ofstream(path) << "this is text, not a PNG";
  try {
    read_png(path);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("cannot read image"), std::string::npos) << what;
  }
}

TEST(Image, WritingIntoAMissingDirectoryThrowsIoError) {
  EXPECT_THROW(write_png(Image(2, 2), "/nonexistent/dir/out.png"), IoError);
  EXPECT_THROW(write_png(Image(), "/tmp/empty.png"), InvalidInput);
}

}  // namespace
}  // namespace unfurl::render

namespace unfurl::render {
namespace {

// The golden comparison itself: the tolerance counts pixels beyond the channel threshold.
TEST(GoldenComparison, CountsPixelsBeyondTheThresholdAndWritesFilesOnFailure) {
  const Image expected(10, 10, {100, 100, 100, 255});
  Image actual = expected;
  actual.set(1, 1, {105, 100, 100, 255});  // within a threshold of 8
  actual.set(2, 2, {100, 120, 100, 255});  // beyond it
  const std::string out = test::test_output_dir("golden_comparison");
  std::filesystem::remove_all(out);

  const test::GoldenResult loose = test::compare_images(actual, expected, {8, 0.01}, out);
  EXPECT_TRUE(loose.passed) << loose.message;  // 1 % of the pixels differ, 1 % allowed
  EXPECT_EQ(loose.largest_diff, 20);
  EXPECT_DOUBLE_EQ(loose.fraction, 0.01);
  EXPECT_FALSE(std::filesystem::exists(out + "/diff.png"));

  const test::GoldenResult strict = test::compare_images(actual, expected, {4, 0.01}, out);
  EXPECT_FALSE(strict.passed) << strict.message;  // 2 % differ by more than 4
  EXPECT_DOUBLE_EQ(strict.fraction, 0.02);
  const Image diff = read_png(out + "/diff.png");
  EXPECT_EQ(diff.at(2, 2)[0], 255);  // marked red
  EXPECT_EQ(diff.at(1, 1)[0], 255);
  EXPECT_NE(diff.at(5, 5)[0], 255);
  EXPECT_EQ(read_png(out + "/actual.png").rgba, actual.rgba);
  EXPECT_EQ(read_png(out + "/expected.png").rgba, expected.rgba);

  EXPECT_FALSE(test::compare_images(Image(3, 3), expected, {255, 1.0}, out).passed);  // size mismatch
}

}  // namespace
}  // namespace unfurl::render
