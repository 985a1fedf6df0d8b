#pragma once
/// Heads-up display drawn with GL (not ImGui): colour-map legends with numbers, a millimetre scale bar
/// and text labels in the HUD font (render/hud_font.h). Layout is computed on the CPU into a HudBatch of
/// quads in pixel coordinates (origin at the top left, y down) and drawn in one call by HudRenderer.
#include <glad/gl.h>

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "render/colormap.h"
#include "render/hud_font.h"
#include "render/shader_program.h"

namespace unfurl::render {

/// Quads to draw over a viewport, in pixels.
class HudBatch {
 public:
  /// A filled rectangle with top-left corner (x, y).
  void rect(float x, float y, float w, float h, const Eigen::Vector4f& rgba);
  /// A rectangle filled with the colour map: t = 0 at the bottom (vertical) or left edge, 1 at the
  /// top or right edge.
  void gradient(float x, float y, float w, float h, bool vertical);
  /// Text with the top-left corner of its capitals at (x, y), each font pixel drawn as scale x scale
  /// pixels (text_rects).
  void text(float x, float y, std::string_view s, int scale, const Eigen::Vector4f& rgba);
  /// A rectangle of one colour-map colour, at t in [0, 1].
  void swatch(float x, float y, float w, float h, float t);

  bool empty() const { return vertices_.empty(); }
  /// Interleaved vertices: x, y, s, t, r, g, b, a, mode (0 flat, 1 colour map; see shaders/overlay.vert),
  /// 6 per quad.
  const std::vector<float>& vertices() const { return vertices_; }
  static constexpr int kFloatsPerVertex = 9;

 private:
  void quad(float x, float y, float w, float h, float s0, float t0, float s1, float t1, const Eigen::Vector4f& rgba,
            float mode);
  std::vector<float> vertices_;
};

/// Draws HudBatches: owns the overlay program and a streaming vertex buffer.
/// Needs a current context; not copyable.
class HudRenderer {
 public:
  /// Compiles shaders/overlay.vert + overlay.frag. Throws GlError on failure.
  HudRenderer();
  HudRenderer(const HudRenderer&) = delete;
  HudRenderer& operator=(const HudRenderer&) = delete;
  ~HudRenderer();

  /// Draws `batch` over the current viewport of `viewport_width` x `viewport_height` pixels with
  /// alpha blending and no depth test; gradient quads sample `colormap`.
  void draw(const HudBatch& batch, const ColormapTexture& colormap, int viewport_width, int viewport_height);

 private:
  ShaderProgram program_;
  GLuint vao_ = 0;
  GLuint vbo_ = 0;
};

/// The longest "nice" length (1, 2 or 5 times a power of ten) not longer than max_length; 0 if
/// max_length is not positive and finite.
double nice_length(double max_length);

/// The default texture square for a surface whose largest extent is `extent` (mm): about 12 squares
/// across it, nice_length(extent / 12); 1 when that is 0 (an empty or flat-to-a-point extent).
double default_square(double extent);

/// A number for a legend or scale bar: up to 3 significant digits, no trailing zeros ("%.3g").
std::string format_number(double value);

/// The scale bar's label for a bar of length_mm (a nice_length): "0.5 mm", "20 mm", and whole
/// millimetres without an exponent from 1000 up ("2000 mm", as a mesh read with --units m gives).
std::string scale_bar_label(double length_mm);

/// One swatch of a discrete legend.
struct LegendClass {
  double t = 0.0;    ///< position in the colour map, [0, 1]
  std::string name;  ///< "elliptic", ...
};

/// What a legend shows.
struct LegendSpec {
  std::string title;   ///< drawn above the bar (may be empty)
  double min = 0.0;    ///< value at the bottom of the bar
  double max = 1.0;    ///< value at the top
  int ticks = 5;       ///< labelled values, evenly spaced, both ends included (>= 2)
  double below = 0.0;  ///< share of the values under min (shown in the colour of min), [0, 1]
  double above = 0.0;  ///< share of the values over max
  /// Non-empty: a discrete legend, one swatch and name per class (highest t on top), no bar.
  std::vector<LegendClass> classes;
};

/// A clipped share as legend text: "1.2%", "0.05%", "<0.01%" for a share under 1e-4.
std::string format_share(double share);

/// Text scale for a viewport: 2 from 600 pixels high, else 1.
int hud_text_scale(int viewport_height);

/// Adds a vertical colour-map legend at the right edge of a viewport: the bar, tick marks, numbers
/// and title on a translucent panel of `panel` colour, text in `ink`. A clipped end has its number
/// prefixed with ">" (top) or "<" (bottom) and a line under the bar says how much is clipped
/// ("1.2% above", "0.3% below"). With classes: a swatch and a name per class instead.
void add_legend(HudBatch& batch, const LegendSpec& legend, int viewport_width, int viewport_height,
                const Eigen::Vector3f& ink, const Eigen::Vector3f& panel);

/// The width in pixels that add_legend takes from the right edge of a viewport `viewport_height`
/// pixels high (its panel and the margin right of it), each tick label counted at least as wide as
/// "-0.000" (so a legend whose numbers are not known yet is not underestimated).
float legend_width(const LegendSpec& legend, int viewport_height);

/// The height in pixels that add_scale_bar takes from the bottom edge (bar, ticks, label, margin).
float scale_bar_height(int viewport_height);

/// Adds a scale bar at the bottom left: a bar of nice_length(25% of the width) millimetres with end
/// ticks and its label ("20 mm"), for a view showing `mm_per_pixel` millimetres per pixel.
/// Returns the bar length in mm (0 if none fits).
double add_scale_bar(HudBatch& batch, double mm_per_pixel, int viewport_width, int viewport_height,
                     const Eigen::Vector3f& ink);

}  // namespace unfurl::render
