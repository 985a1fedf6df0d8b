#include "render/hud_font.h"

#include <stb_easy_font.h>

#include <algorithm>
#include <cstring>
#include <string>

namespace unfurl::render {

namespace {

constexpr int kBytesPerQuad = 64;      // four vertices of x, y, z (float) and rgba8
constexpr int kMaxQuadsPerGlyph = 11;  // 'X', the most of any printable character

}  // namespace

std::vector<GlyphRect> text_rects(std::string_view text, int scale) {
  std::string s(text);
  for (char& c : s) {
    if (c < ' ' || c > '~') c = '?';  // stb_easy_font indexes its tables by c - 32 and reads '\n'
  }
  std::vector<char> buffer(s.size() * kMaxQuadsPerGlyph * kBytesPerQuad + kBytesPerQuad);
  const int n = stb_easy_font_print(0.0f, 0.0f, s.data(), nullptr, buffer.data(), static_cast<int>(buffer.size()));
  std::vector<GlyphRect> out;
  out.reserve(static_cast<std::size_t>(n));
  const float k = static_cast<float>(std::max(scale, 1));
  for (int q = 0; q < n; ++q) {
    // Vertices 0 and 2 of each quad are its top-left and bottom-right corners.
    float v0[2], v2[2];
    std::memcpy(v0, buffer.data() + q * kBytesPerQuad, sizeof v0);
    std::memcpy(v2, buffer.data() + q * kBytesPerQuad + 32, sizeof v2);
    out.push_back({k * v0[0], k * v0[1], k * (v2[0] - v0[0]), k * (v2[1] - v0[1])});
  }
  return out;
}

int text_width(std::string_view text, int scale) {
  float right = 0.0f;
  for (const GlyphRect& r : text_rects(text, scale)) right = std::max(right, r.x + r.w);
  return static_cast<int>(right);
}

}  // namespace unfurl::render
