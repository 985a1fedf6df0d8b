// Renders the HUD's text (the heat-map legend of the golden heat_sphere_legend.png, view labels and a
// scale-bar label) at scales 1 and 2 with the built-in 5x7 bitmap font and with stb_easy_font, and
// writes font_bitmap.png and font_stb_easy.png to the folder given as the only argument. The images in
// docs/images/ were made with it; the choice they support is explained in src/render/bitmap_font.h.
//   build/tests/render/unfurl_font_comparison docs/images
#include <stb_easy_font.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "render/bitmap_font.h"
#include "render/hud.h"
#include "render/image.h"
#include "render/osmesa_context.h"
#include "render/renderer.h"

namespace {

using namespace unfurl::render;

// A font for HudBatch: its text width and cap height at a scale, and how it adds a string.
struct HudFont {
  std::function<int(const std::string&, int)> width;
  int height = 0;  // at scale 1
  std::function<void(HudBatch&, float, float, const std::string&, int, const Eigen::Vector4f&)> draw;
};

HudFont bitmap_font() {
  return {[](const std::string& s, int scale) { return text_width(s, scale); }, kGlyphHeight,
          [](HudBatch& b, float x, float y, const std::string& s, int scale, const Eigen::Vector4f& c) {
            b.text(x, y, s, scale, c);
          }};
}

// stb_easy_font: each of its quads becomes one HUD rect.
HudFont stb_easy_font() {
  // Quads of `s` drawn at the origin (x, y, z, rgba8 per vertex, four vertices each, y down).
  auto quads = [](const std::string& s) {
    std::string copy = s;
    std::vector<char> buffer(64 * 1024);
    const int n = stb_easy_font_print(0, 0, copy.data(), nullptr, buffer.data(), static_cast<int>(buffer.size()));
    std::vector<std::array<float, 4>> out;  // x0, y0, x1, y1
    for (int q = 0; q < n; ++q) {
      const float* v0 = reinterpret_cast<const float*>(buffer.data() + 64 * q);
      const float* v2 = reinterpret_cast<const float*>(buffer.data() + 64 * q + 32);
      out.push_back({v0[0], v0[1], v2[0], v2[1]});
    }
    return out;
  };
  // Inked width, as text_width (stb_easy_font_width counts the spacing after the last glyph).
  auto width = [quads](const std::string& s, int scale) {
    float w = 0;
    for (const auto& q : quads(s)) w = std::max(w, q[2]);
    return scale * static_cast<int>(w);
  };
  auto draw = [quads](HudBatch& b, float x, float y, const std::string& s, int scale, const Eigen::Vector4f& c) {
    for (const auto& q : quads(s))
      b.rect(x + scale * q[0], y + scale * q[1], scale * (q[2] - q[0]), scale * (q[3] - q[1]), c);
  };
  return {width, 7, draw};  // digits and capitals span rows 0..6 of its cell, as the bitmap font's
}

// add_legend's layout (src/render/hud.cpp) with any font.
void legend(HudBatch& batch, const HudFont& font, const LegendSpec& legend, float right, float top, int scale,
            const Eigen::Vector3f& ink, const Eigen::Vector3f& panel) {
  const int ticks = legend.ticks;
  const float margin = 8.0f * scale, bar_w = 10.0f * scale, bar_h = 60.0f * scale;
  const float text_h = static_cast<float>(font.height * scale);
  std::vector<std::string> labels;
  int label_w = 0;
  for (int i = 0; i < ticks; ++i) {
    labels.push_back(format_number(legend.min + (legend.max - legend.min) * i / (ticks - 1)));
    label_w = std::max(label_w, font.width(labels.back(), scale));
  }
  const float gap = 3.0f * scale, tick_len = 3.0f * scale;
  const float content_w = bar_w + tick_len + gap + static_cast<float>(label_w);
  const float panel_w = std::max(content_w, static_cast<float>(font.width(legend.title, scale))) + 2 * margin;
  const float title_h = text_h + 2.0f * gap;
  const float panel_h = bar_h + title_h + text_h + 2 * margin;
  const float panel_x = right - panel_w;
  const Eigen::Vector4f ink4(ink.x(), ink.y(), ink.z(), 1.0f);
  batch.rect(panel_x, top, panel_w, panel_h, Eigen::Vector4f(panel.x(), panel.y(), panel.z(), 0.8f));
  const float x = panel_x + margin;
  font.draw(batch, x, top + margin, legend.title, scale, ink4);
  const float bar_y = std::round(top + margin + title_h + 0.5f * text_h);
  batch.rect(x - 1, bar_y - 1, bar_w + 2, bar_h + 2, ink4);
  batch.gradient(x, bar_y, bar_w, bar_h, true);
  for (int i = 0; i < ticks; ++i) {
    const float y = bar_y + bar_h * (1.0f - static_cast<float>(i) / (ticks - 1));
    batch.rect(x + bar_w, std::round(y - 0.5f * scale), tick_len, static_cast<float>(scale), ink4);
    font.draw(batch, x + bar_w + tick_len + gap, std::round(y - 0.5f * text_h), labels[i], scale, ink4);
  }
}

void sheet(const HudFont& font, const std::string& path) {
  constexpr int kWidth = 480, kHeight = 312;
  OsmesaContext context(kWidth, kHeight);
  Renderer renderer(RendererOptions{0});
  const Eigen::Vector3f ink(0.08f, 0.08f, 0.1f), paper(1.0f, 1.0f, 1.0f), panel(0.92f, 0.92f, 0.92f);
  const Eigen::Vector4f ink4(ink.x(), ink.y(), ink.z(), 1.0f);
  HudBatch batch;
  // What the HUD shows: view labels (method names), legend titles (src/core/analysis/scalar_fields.cpp),
  // scale-bar labels and numbers ("%.3g"), then the rest of the alphabet.
  const std::vector<std::string> lines = {"Catmull  geodesic  projection",  "dp  dq  log2 area  K 1/mm2",
                                          "sym. Dirichlet  flipped  piece", "point class  curve err  20 mm",
                                          "-0.000375  1.23e+04  0.5  -1",   "ABCDEFGHIJKLMNOPQRSTUVWXYZ",
                                          "abcdefghijklmnopqrstuvwxyz",     "0123456789 ()[]/%.,:+-_"};
  // Scale 1 in the top band, scale 2 below it: sample lines on the left, the legend on the right.
  for (int scale : {1, 2}) {
    const float top = scale == 1 ? 8.0f : 112.0f;
    float y = top;
    for (const std::string& s : lines) {
      font.draw(batch, 8.0f, y, s, scale, ink4);
      y += static_cast<float>((font.height + 4) * scale);
    }
    legend(batch, font, LegendSpec{"z mm", -50, 50, 5}, kWidth - 8.0f, top, scale, ink, panel);
    if (scale == 1) legend(batch, font, LegendSpec{"K 1/mm2", -4e-4, 4e-4, 5}, kWidth - 76.0f, top, 1, ink, panel);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, kWidth, kHeight);
  glClearColor(paper.x(), paper.y(), paper.z(), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  renderer.hud().draw(batch, renderer.colormap(ColormapKind::turbo), kWidth, kHeight);
  write_png(context.read_pixels(), path);
  std::printf("wrote %s\n", path.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT_FOLDER\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  sheet(bitmap_font(), dir + "/font_bitmap.png");
  sheet(stb_easy_font(), dir + "/font_stb_easy.png");
  return 0;
}
