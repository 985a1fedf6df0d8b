#pragma once
/// RGBA8 images: what the renderer reads back, and what PNG files hold (stb_image / stb_image_write,
/// Debian's libstb).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace unfurl::render {

/// One RGBA pixel, 8 bits per channel.
using Rgba8 = std::array<std::uint8_t, 4>;

/// A width x height RGBA8 image, rows stored top row first, 4 bytes per pixel, no padding.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  ///< width * height * 4 bytes

  Image() = default;
  /// An image of the given size filled with `fill`. Throws InvalidInput for negative sizes.
  Image(int width, int height, Rgba8 fill = {0, 0, 0, 0});

  /// Pixel at column x, row y (row 0 is the top). No bounds check beyond an assert.
  Rgba8 at(int x, int y) const;
  void set(int x, int y, Rgba8 value);
  bool empty() const { return width == 0 || height == 0; }
};

/// Writes `image` as an 8-bit RGBA PNG. Throws IoError naming `path` if it cannot be written, and
/// InvalidInput if the image is empty or its buffer does not match its size.
void write_png(const Image& image, const std::string& path);

/// The PNG bytes of `image` in memory (what write_png writes); `name` appears in the errors.
/// Throws InvalidInput as write_png.
std::string png_bytes(const Image& image, const std::string& name);

/// Reads a PNG (or any format stb_image reads) as RGBA8, top row first. Throws IoError naming `path`
/// and stb_image's reason if the file is missing or not an image.
Image read_png(const std::string& path);

}  // namespace unfurl::render
