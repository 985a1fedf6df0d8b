#include "render/image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cassert>
#include <cstring>
#include <filesystem>

#include "core/error.h"

namespace unfurl::render {

Image::Image(int w, int h, Rgba8 fill) : width(w), height(h) {
  if (w < 0 || h < 0) {
    throw InvalidInput(error_message("Image", "negative size " + std::to_string(w) + "x" + std::to_string(h)));
  }
  rgba.resize(static_cast<std::size_t>(w) * h * 4);
  for (std::size_t i = 0; i < rgba.size(); i += 4) std::memcpy(&rgba[i], fill.data(), 4);
}

Rgba8 Image::at(int x, int y) const {
  assert(x >= 0 && x < width && y >= 0 && y < height);
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
  return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

void Image::set(int x, int y, Rgba8 value) {
  assert(x >= 0 && x < width && y >= 0 && y < height);
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
  std::memcpy(&rgba[i], value.data(), 4);
}

namespace {
void append_bytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}
}  // namespace

std::string png_bytes(const Image& image, const std::string& path) {
  if (image.empty() || image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw InvalidInput(error_message(path, "png: empty image or buffer size does not match " +
                                               std::to_string(image.width) + "x" + std::to_string(image.height)));
  }
  std::string out;
  if (!stbi_write_png_to_func(append_bytes, &out, image.width, image.height, 4, image.rgba.data(), image.width * 4))
    throw InvalidInput(error_message(path, "png: the image could not be encoded"));
  return out;
}

void write_png(const Image& image, const std::string& path) {
  if (image.empty() || image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw InvalidInput(error_message(path, "write_png: empty image or buffer size does not match " +
                                               std::to_string(image.width) + "x" + std::to_string(image.height)));
  }
  if (!stbi_write_png(path.c_str(), image.width, image.height, 4, image.rgba.data(), image.width * 4)) {
    throw IoError(error_message(path, "cannot write PNG"));
  }
}

Image read_png(const std::string& path) {
  if (!std::filesystem::exists(path)) throw IoError(error_message(path, "no such file"));
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) {
    const char* reason = stbi_failure_reason();
    throw IoError(error_message(path, std::string("cannot read image: ") + (reason ? reason : "unknown reason")));
  }
  Image image(w, h);
  std::memcpy(image.rgba.data(), data, image.rgba.size());
  stbi_image_free(data);
  return image;
}

}  // namespace unfurl::render
