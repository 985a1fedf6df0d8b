#include "render/texture.h"

#include <algorithm>
#include <cstring>
#include <vector>

#include "core/error.h"
#include "render/gl_context.h"

namespace unfurl::render {

float max_anisotropy() {
  if (!GLAD_GL_EXT_texture_filter_anisotropic && !GLAD_GL_ARB_texture_filter_anisotropic) return 1.0f;
  GLfloat a = 1.0f;
  glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &a);  // same enum value as the _EXT name
  return std::max(a, 1.0f);
}

ImageTexture::ImageTexture(const Image& image) : width_(image.width), height_(image.height) {
  if (image.empty()) throw InvalidInput(error_message("ImageTexture", "empty image"));
  // GL's t = 0 is the first row uploaded; upload bottom row first so that the image is upright in UV
  // space (v up).
  const std::size_t row = static_cast<std::size_t>(image.width) * 4;
  std::vector<std::uint8_t> bottom_up(image.rgba.size());
  for (int r = 0; r < image.height; ++r) {
    std::memcpy(bottom_up.data() + row * r, image.rgba.data() + row * (image.height - 1 - r), row);
  }
  texture_ = GlTexture::create();
  glBindTexture(GL_TEXTURE_2D, texture_.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  anisotropy_ = std::min(max_anisotropy(), 16.0f);
  if (anisotropy_ > 1.0f) glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, anisotropy_);
  glBindTexture(GL_TEXTURE_2D, 0);
  check_gl_error("ImageTexture");
}

ImageTexture ImageTexture::load(const std::string& path) {
  try {
    return ImageTexture(read_png(path));
  } catch (const IoError&) {
    throw;
  } catch (const std::exception& e) {
    throw IoError(error_message(path, e.what()));
  }
}

}  // namespace unfurl::render
