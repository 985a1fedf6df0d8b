#pragma once
/// A tiny built-in 5x7 bitmap font (printable ASCII) for the heads-up display: legend numbers, the scale
/// bar and view labels, drawn with GL (no ImGui, no font files).
#include <glad/gl.h>

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string_view>

#include "render/gl_name.h"

namespace unfurl::render {

constexpr int kGlyphWidth = 5;  ///< pixels of a glyph, at scale 1
constexpr int kGlyphHeight = 7;
constexpr int kGlyphAdvance = 6;  ///< glyph plus one column of spacing
constexpr char kFirstGlyph = ' ';
constexpr char kLastGlyph = '~';
constexpr int kGlyphCount = kLastGlyph - kFirstGlyph + 1;

/// The five columns of glyph `c` (bit 0 is the top row). Characters outside ' '..'~' give '?'.
std::array<std::uint8_t, kGlyphWidth> glyph_columns(char c);

/// Whether pixel (x, y) of glyph `c` is set, x in [0, 5), y in [0, 7) from the top; false outside.
bool glyph_pixel(char c, int x, int y);

/// Width in pixels of `text` drawn at integer `scale` (no trailing spacing column).
int text_width(std::string_view text, int scale);

/// The font as a GL_TEXTURE_2D atlas (R8, nearest filtering): glyph i occupies texels
/// [i * kGlyphAdvance, i * kGlyphAdvance + 5) x [0, 7) of a (kGlyphCount * 6) x 8 texture, row 0 at the
/// top (texture t = 0). Needs a current context; move-only.
class FontTexture {
 public:
  FontTexture();

  GLuint id() const { return texture_.get(); }
  /// Texture coordinates (s0, t0, s1, t1) of the glyph's 5x7 box, t0 at its top row.
  Eigen::Vector4f glyph_box(char c) const;

  static constexpr int kAtlasWidth = kGlyphCount * kGlyphAdvance;
  static constexpr int kAtlasHeight = 8;

 private:
  GlTexture texture_;
};

}  // namespace unfurl::render
