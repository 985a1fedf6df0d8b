#include "render/hud.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/gl_context.h"

namespace unfurl::render {

void HudBatch::quad(float x, float y, float w, float h, float s0, float t0, float s1, float t1,
                    const Eigen::Vector4f& c, float mode) {
  const float corners[6][4] = {{x, y, s0, t0}, {x, y + h, s0, t1},     {x + w, y + h, s1, t1},
                               {x, y, s0, t0}, {x + w, y + h, s1, t1}, {x + w, y, s1, t0}};
  for (const auto& p : corners) {
    vertices_.insert(vertices_.end(), {p[0], p[1], p[2], p[3], c[0], c[1], c[2], c[3], mode});
  }
}

void HudBatch::rect(float x, float y, float w, float h, const Eigen::Vector4f& rgba) {
  quad(x, y, w, h, 0.0f, 0.0f, 0.0f, 0.0f, rgba, 0.0f);
}

void HudBatch::gradient(float x, float y, float w, float h, bool vertical) {
  const Eigen::Vector4f white(1.0f, 1.0f, 1.0f, 1.0f);
  if (vertical) {
    // s carries t: 1 at the top edge (y), 0 at the bottom (y + h).
    const float corners[6][3] = {{x, y, 1.0f}, {x, y + h, 0.0f},     {x + w, y + h, 0.0f},
                                 {x, y, 1.0f}, {x + w, y + h, 0.0f}, {x + w, y, 1.0f}};
    for (const auto& p : corners)
      vertices_.insert(vertices_.end(), {p[0], p[1], p[2], 0.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f});
  } else {
    quad(x, y, w, h, 0.0f, 0.0f, 1.0f, 0.0f, white, 1.0f);
  }
}

void HudBatch::swatch(float x, float y, float w, float h, float t) {
  quad(x, y, w, h, t, 0.0f, t, 0.0f, Eigen::Vector4f(1.0f, 1.0f, 1.0f, 1.0f), 1.0f);
}

void HudBatch::text(float x, float y, std::string_view s, int scale, const Eigen::Vector4f& rgba) {
  for (const GlyphRect& r : text_rects(s, scale)) rect(x + r.x, y + r.y, r.w, r.h, rgba);
}

HudRenderer::HudRenderer() : program_(ShaderProgram::from_embedded({"overlay.vert", "overlay.frag"})) {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  const GLsizei stride = HudBatch::kFloatsPerVertex * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(2 * sizeof(float)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(4 * sizeof(float)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(8 * sizeof(float)));
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  check_gl_error("HudRenderer");
}

HudRenderer::~HudRenderer() {
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (vbo_) glDeleteBuffers(1, &vbo_);
}

void HudRenderer::draw(const HudBatch& batch, const ColormapTexture& colormap, int viewport_width,
                       int viewport_height) {
  if (batch.empty()) return;
  const std::vector<float>& v = batch.vertices();
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  program_.use();
  program_.set("u_viewport_size", glm::vec2(static_cast<float>(viewport_width), static_cast<float>(viewport_height)));
  program_.set("u_colormap", 1);
  program_.set("u_colormap_size", colormap.size());
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_1D, colormap.id());
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size() / HudBatch::kFloatsPerVertex));
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glActiveTexture(GL_TEXTURE0);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glEnable(GL_DEPTH_TEST);
  check_gl_error("HudRenderer::draw");
}

double nice_length(double max_length) {
  if (!(max_length > 0.0) || !std::isfinite(max_length)) return 0.0;
  const double p = std::pow(10.0, std::floor(std::log10(max_length)));
  for (double m : {5.0, 2.0, 1.0}) {
    if (m * p <= max_length * (1.0 + 1e-12)) return m * p;
  }
  return p;
}

double default_square(double extent) {
  const double s = nice_length(extent / 12.0);
  return s > 0.0 ? s : 1.0;
}

std::string format_number(double value) {
  if (std::abs(value) < 1e-12) value = 0.0;  // avoid "-0" and "1e-17" at a zero tick
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", value);
  return buf;
}

std::string scale_bar_label(double length_mm) {
  if (length_mm < 1000) return format_number(length_mm) + " mm";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.0f mm", length_mm);
  return buf;
}

int hud_text_scale(int viewport_height) { return viewport_height >= 600 ? 2 : 1; }

namespace {

// The discrete legend of add_legend: a swatch and a name per class, highest t on top.
void add_class_legend(HudBatch& batch, const LegendSpec& legend, int viewport_width, int viewport_height,
                      const Eigen::Vector4f& ink4, const Eigen::Vector3f& panel) {
  const int scale = hud_text_scale(viewport_height);
  const float margin = 8.0f * scale;
  const float gap = 3.0f * scale;
  const float text_h = static_cast<float>(kGlyphHeight * scale);
  const float box = text_h + 2.0f * scale;
  std::vector<LegendClass> rows = legend.classes;
  std::stable_sort(rows.begin(), rows.end(), [](const LegendClass& a, const LegendClass& b) { return a.t > b.t; });
  int name_w = 0;
  for (const LegendClass& c : rows) name_w = std::max(name_w, text_width(c.name, scale));
  const int title_w = text_width(legend.title, scale);
  const float title_h = legend.title.empty() ? 0.0f : text_h + 2.0f * gap;
  const float rows_h = static_cast<float>(rows.size()) * (box + gap) - gap;
  const float panel_w = std::max(box + gap + static_cast<float>(name_w), static_cast<float>(title_w)) + 2 * margin;
  const float panel_h = title_h + rows_h + 2 * margin;
  const float panel_x = static_cast<float>(viewport_width) - panel_w - margin;
  const float panel_y = std::round(0.5f * (static_cast<float>(viewport_height) - panel_h));
  batch.rect(panel_x, panel_y, panel_w, panel_h, Eigen::Vector4f(panel.x(), panel.y(), panel.z(), 0.8f));
  const float x = panel_x + margin;
  if (!legend.title.empty()) batch.text(x, panel_y + margin, legend.title, scale, ink4);
  float y = panel_y + margin + title_h;
  for (const LegendClass& c : rows) {
    batch.rect(x - 1, y - 1, box + 2, box + 2, ink4);  // frame
    batch.swatch(x, y, box, box, static_cast<float>(c.t));
    batch.text(x + box + gap, std::round(y + 0.5f * (box - text_h)), c.name, scale, ink4);
    y += box + gap;
  }
}

}  // namespace

std::string format_share(double share) {
  if (share < 1e-4) return "<0.01%";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g%%", 100.0 * share);
  return buf;
}

void add_legend(HudBatch& batch, const LegendSpec& legend, int viewport_width, int viewport_height,
                const Eigen::Vector3f& ink, const Eigen::Vector3f& panel) {
  const Eigen::Vector4f ink4(ink.x(), ink.y(), ink.z(), 1.0f);
  if (!legend.classes.empty()) {
    add_class_legend(batch, legend, viewport_width, viewport_height, ink4, panel);
    return;
  }
  const int scale = hud_text_scale(viewport_height);
  const int ticks = std::max(legend.ticks, 2);
  const float margin = 8.0f * scale;
  const float bar_w = 10.0f * scale;
  const float bar_h = std::round(std::min(0.6f * viewport_height, 160.0f * scale));
  const float text_h = static_cast<float>(kGlyphHeight * scale);
  std::vector<std::string> labels;
  int label_w = 0;
  for (int i = 0; i < ticks; ++i) {
    const double v = legend.min + (legend.max - legend.min) * i / (ticks - 1);
    std::string label = format_number(v);
    if (i == 0 && legend.below > 0) label = "<" + label;
    if (i == ticks - 1 && legend.above > 0) label = ">" + label;
    labels.push_back(label);
    label_w = std::max(label_w, text_width(labels.back(), scale));
  }
  std::vector<std::string> notes;  // what is clipped, under the bar
  if (legend.above > 0) notes.push_back(format_share(legend.above) + " above");
  if (legend.below > 0) notes.push_back(format_share(legend.below) + " below");
  const float gap = 3.0f * scale;
  const float tick_len = 3.0f * scale;
  float content_w = bar_w + tick_len + gap + static_cast<float>(label_w);
  for (const std::string& n : notes) content_w = std::max(content_w, static_cast<float>(text_width(n, scale)));
  const int title_w = text_width(legend.title, scale);
  const float panel_w = std::max(content_w, static_cast<float>(title_w)) + 2 * margin;
  const float title_h = legend.title.empty() ? 0.0f : text_h + 2.0f * gap;
  const float notes_h = static_cast<float>(notes.size()) * (text_h + gap);
  const float panel_h = bar_h + title_h + text_h + notes_h + 2 * margin;
  const float panel_x = static_cast<float>(viewport_width) - panel_w - margin;
  const float panel_y = std::round(0.5f * (static_cast<float>(viewport_height) - panel_h));
  batch.rect(panel_x, panel_y, panel_w, panel_h, Eigen::Vector4f(panel.x(), panel.y(), panel.z(), 0.8f));
  const float x = panel_x + margin;
  if (!legend.title.empty()) batch.text(x, panel_y + margin, legend.title, scale, ink4);
  const float bar_y = std::round(panel_y + margin + title_h + 0.5f * text_h);
  batch.rect(x - 1, bar_y - 1, bar_w + 2, bar_h + 2, ink4);  // frame
  batch.gradient(x, bar_y, bar_w, bar_h, true);
  for (int i = 0; i < ticks; ++i) {
    const float y = bar_y + bar_h * (1.0f - static_cast<float>(i) / (ticks - 1));
    batch.rect(x + bar_w, std::round(y - 0.5f * scale), tick_len, static_cast<float>(scale), ink4);
    batch.text(x + bar_w + tick_len + gap, std::round(y - 0.5f * text_h), labels[i], scale, ink4);
  }
  float note_y = bar_y + bar_h + 0.5f * text_h + gap;
  for (const std::string& n : notes) {
    batch.text(x, std::round(note_y), n, scale, ink4);
    note_y += text_h + gap;
  }
}

float legend_width(const LegendSpec& legend, int viewport_height) {
  const int scale = hud_text_scale(viewport_height);
  const float margin = 8.0f * scale;
  const float gap = 3.0f * scale;
  const int title_w = text_width(legend.title, scale);
  float content_w = 0;
  if (!legend.classes.empty()) {
    const float box = static_cast<float>(kGlyphHeight * scale) + 2.0f * scale;
    int name_w = 0;
    for (const LegendClass& c : legend.classes) name_w = std::max(name_w, text_width(c.name, scale));
    content_w = box + gap + static_cast<float>(name_w);
  } else {
    const int ticks = std::max(legend.ticks, 2);
    int label_w = text_width("-0.000", scale);
    for (int i = 0; i < ticks; ++i) {
      const double v = legend.min + (legend.max - legend.min) * i / (ticks - 1);
      label_w = std::max(label_w, text_width(format_number(v), scale) + text_width("<", scale));
    }
    content_w = 10.0f * scale + 3.0f * scale + gap + static_cast<float>(label_w);
    if (legend.above > 0)
      content_w = std::max(content_w, static_cast<float>(text_width(format_share(legend.above) + " above", scale)));
    if (legend.below > 0)
      content_w = std::max(content_w, static_cast<float>(text_width(format_share(legend.below) + " below", scale)));
  }
  return std::max(content_w, static_cast<float>(title_w)) + 3 * margin;
}

float scale_bar_height(int viewport_height) {
  const int scale = hud_text_scale(viewport_height);
  return static_cast<float>((10 + 2 + kGlyphHeight + 2) * scale);
}

double add_scale_bar(HudBatch& batch, double mm_per_pixel, int viewport_width, int viewport_height,
                     const Eigen::Vector3f& ink) {
  const double length_mm = nice_length(0.25 * viewport_width * mm_per_pixel);
  if (length_mm <= 0.0) return 0.0;
  const int scale = hud_text_scale(viewport_height);
  const float length_px = static_cast<float>(length_mm / mm_per_pixel);
  const float margin = 10.0f * scale;
  const float thick = 2.0f * scale;
  const float tick_h = 8.0f * scale;
  const float x = margin;
  const float y = static_cast<float>(viewport_height) - margin - thick;
  const Eigen::Vector4f ink4(ink.x(), ink.y(), ink.z(), 1.0f);
  batch.rect(x, y, length_px, thick, ink4);
  batch.rect(x, y + thick - tick_h, thick, tick_h, ink4);
  batch.rect(x + length_px - thick, y + thick - tick_h, thick, tick_h, ink4);
  const std::string label = scale_bar_label(length_mm);
  const float label_w = static_cast<float>(text_width(label, scale));
  if (label_w + 2 * thick + 4.0f * scale <= length_px) {
    // Centred above the bar, between the end ticks.
    batch.text(std::round(x + 0.5f * (length_px - label_w)), y - static_cast<float>((kGlyphHeight + 2) * scale), label,
               scale, ink4);
  } else {
    // Too long for the bar: to its right, bottom-aligned with it.
    batch.text(std::round(x + length_px + 4.0f * scale), y + thick - static_cast<float>(kGlyphHeight * scale), label,
               scale, ink4);
  }
  return length_mm;
}

}  // namespace unfurl::render
