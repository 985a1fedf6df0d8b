#pragma once
/// The heads-up display's font: stb_easy_font (Sean Barrett, 2015, public domain; Debian's libstb-dev),
/// whose glyphs are horizontal and vertical strokes on a grid of whole pixels, turned here into
/// rectangles that HudBatch draws as flat quads (no texture). Digits and capitals are 7 pixels high,
/// lowercase g, j, p, q, y descend 2 more; advances are 3 to 9 pixels.
///
/// Chosen over the hand-made 5x7 bitmap font it replaced after rendering the HUD's text with both
/// (docs/images/font_bitmap.png, font_stb_easy.png: legends and labels at scales 1 and 2, made by
/// tests/render/font_comparison.cpp of commit 7f71fc4, removed with that font): the 5x7
/// cell has no room for descenders, so its g, p, q and y are squeezed above the baseline, where g reads
/// as 9 and p as a small P ("lo92 area", "9eodesic", "Projection"), and the HUD's titles and labels are
/// mostly such lowercase words (dp, dq, log2 area, geodesic, projection, flipped, piece).
/// stb_easy_font's digits are squarer than the bitmap font's but stay distinct at both scales.
#include <string_view>
#include <vector>

namespace unfurl::render {

constexpr int kGlyphHeight = 7;   ///< pixels of digits and capitals at scale 1, from the top of the text
constexpr int kGlyphDescent = 2;  ///< pixels below them reached by g, j, p, q, y

/// A filled rectangle of a glyph stroke, in pixels from the text's top-left corner (y down).
struct GlyphRect {
  float x = 0, y = 0, w = 0, h = 0;
};

/// The strokes of `text` at integer `scale` >= 1 (each font pixel scale x scale pixels), with the top of
/// its digits and capitals at y = 0. Characters outside ' '..'~' ('\n' included) are drawn as '?'.
std::vector<GlyphRect> text_rects(std::string_view text, int scale);

/// Width in pixels of `text` at `scale`, from x = 0 to the right edge of its rightmost stroke (so
/// trailing spaces and the last glyph's spacing do not count); 0 for empty or blank text.
int text_width(std::string_view text, int scale);

}  // namespace unfurl::render
