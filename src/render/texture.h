#pragma once
/// Surface textures laid through the UVs: procedural patterns computed in mesh.frag (checker, stripes,
/// grid, analytically antialiased with fwidth) and image textures (stb_image, mipmapped, anisotropic
/// filtering where GL_EXT_texture_filter_anisotropic or GL_ARB_texture_filter_anisotropic exists).
#include <glad/gl.h>

#include <Eigen/Core>
#include <string>

#include "render/gl_name.h"
#include "render/image.h"

namespace unfurl::render {

/// What is laid on a surface through its UVs.
enum class TextureKind {
  plain,    ///< color_a everywhere
  checker,  ///< squares of side `square`, color_a at [0, square)^2
  stripes,  ///< bands of width `square` across u (constant along v), color_a first
  grid,     ///< lines color_b every `square`, `grid_line` * square wide, on color_a
  image,    ///< an ImageTexture, one copy of the image per square x square tile
};

class ImageTexture;

/// Texture parameters. `square` is in UV units: millimetres for flattened UVs (a 10 mm checker is
/// square = 10), parameter units for Catmull UVs.
struct TextureStyle {
  TextureKind kind = TextureKind::checker;
  double square = 10.0;
  Eigen::Vector3f color_a{0.94f, 0.94f, 0.92f};
  Eigen::Vector3f color_b{0.16f, 0.18f, 0.22f};
  float grid_line = 0.08f;              ///< grid line width as a share of `square`
  const ImageTexture* image = nullptr;  ///< required when kind == image (not owned)
};

/// Largest anisotropy the current context supports (GL_MAX_TEXTURE_MAX_ANISOTROPY), or 1 without the
/// extension.
float max_anisotropy();

/// An RGBA8 GL_TEXTURE_2D with a full mipmap chain, trilinear filtering, repeat wrapping and the
/// largest supported anisotropy (up to 16). Needs a current context; move-only.
class ImageTexture {
 public:
  /// Uploads `image` (top row first; it appears upright for increasing v). Throws InvalidInput for an
  /// empty image.
  explicit ImageTexture(const Image& image);
  /// Loads an image file with stb_image. Throws IoError naming `path` if it is missing or unreadable.
  static ImageTexture load(const std::string& path);

  GLuint id() const { return texture_.get(); }
  int width() const { return width_; }
  int height() const { return height_; }
  /// The anisotropy set on the texture (1 when the extension is absent).
  float anisotropy() const { return anisotropy_; }

 private:
  GlTexture texture_;
  int width_ = 0;
  int height_ = 0;
  float anisotropy_ = 1.0f;
};

}  // namespace unfurl::render
