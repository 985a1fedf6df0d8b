#include "core/io/png_encode.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"

namespace unfurl {
namespace {

std::uint32_t u32(const std::string& s, std::size_t at) {
  return (std::uint32_t(static_cast<unsigned char>(s[at])) << 24) | (std::uint32_t(static_cast<unsigned char>(s[at + 1])) << 16) |
         (std::uint32_t(static_cast<unsigned char>(s[at + 2])) << 8) | std::uint32_t(static_cast<unsigned char>(s[at + 3]));
}

TEST(PngEncode, ChunksCarryTheSizeValidCrcsAndTheRowsUnfiltered) {
  const std::vector<unsigned char> rgb = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18};  // 3 x 2
  const std::string png = encode_png_rgb(3, 2, rgb);
  ASSERT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n"));
  std::size_t at = 8;
  std::vector<std::string> types;
  std::string idat;
  while (at < png.size()) {
    const std::uint32_t len = u32(png, at);
    const std::string type = png.substr(at + 4, 4), data = png.substr(at + 8, len);
    const std::string body = type + data;
    EXPECT_EQ(u32(png, at + 8 + len), crc32(0L, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size())))
        << type;
    if (type == "IHDR") {
      EXPECT_EQ(u32(data, 0), 3u);
      EXPECT_EQ(u32(data, 4), 2u);
      EXPECT_EQ(data[8], 8);  // bit depth
      EXPECT_EQ(data[9], 2);  // RGB
    }
    if (type == "IDAT") idat += data;
    types.push_back(type);
    at += 12 + len;
  }
  EXPECT_EQ(types, (std::vector<std::string>{"IHDR", "IDAT", "IEND"}));
  std::vector<unsigned char> raw(2 * (1 + 9));
  uLongf n = static_cast<uLongf>(raw.size());
  ASSERT_EQ(uncompress(raw.data(), &n, reinterpret_cast<const Bytef*>(idat.data()), static_cast<uLong>(idat.size())), Z_OK);
  ASSERT_EQ(n, raw.size());
  for (int y = 0; y < 2; ++y) {
    EXPECT_EQ(raw[static_cast<std::size_t>(y) * 10], 0);  // filter: none
    for (int i = 0; i < 9; ++i) EXPECT_EQ(raw[static_cast<std::size_t>(y) * 10 + 1 + i], rgb[static_cast<std::size_t>(y) * 9 + i]);
  }
}

TEST(PngEncode, RefusesBytesThatDoNotMatchTheSize) {
  EXPECT_THROW(encode_png_rgb(2, 2, std::vector<unsigned char>(11)), InvalidInput);
  EXPECT_THROW(encode_png_rgb(0, 1, {}), InvalidInput);
}

}  // namespace
}  // namespace unfurl
