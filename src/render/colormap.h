#pragma once
/// Perceptual colour maps for heat maps, as small tables that the CPU (legend, tests) and the GPU
/// (a 1D texture read by mesh.frag and overlay.frag) interpolate identically: entry i sits at
/// t = i / (N - 1), linear in between, t clamped to [0, 1].
#include <glad/gl.h>

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "render/gl_name.h"

namespace unfurl::render {

/// viridis: matplotlib's (van der Walt, Smith, Firing; CC0), 16 samples of its 256-entry table.
/// turbo: Google's (Mikhailov 2019; Apache-2.0), 16 samples of its 256-entry table.
/// diverging: ColorBrewer RdBu (Brewer; Apache-2.0), 11 classes, blue for low, red for high.
enum class ColormapKind { viridis, turbo, diverging };

using Rgb8 = std::array<std::uint8_t, 3>;

/// The table of a colour map (sRGB, 8 bits per channel), low values first.
std::span<const Rgb8> colormap_table(ColormapKind kind);

/// Lower-case name: "viridis", "turbo", "diverging".
std::string_view colormap_name(ColormapKind kind);

/// Colour (sRGB in [0, 1]) at t in [0, 1] (clamped; NaN maps to t = 0), interpolated in the table.
Eigen::Vector3f colormap_color(ColormapKind kind, double t);

/// A colour-map table uploaded as a GL_TEXTURE_1D (RGB8, linear filtering, clamp to edge) of
/// size() texels; sample it at (t (N - 1) + 0.5) / N to get exactly colormap_color(kind, t).
/// Needs a current context; move-only.
class ColormapTexture {
 public:
  explicit ColormapTexture(ColormapKind kind);

  GLuint id() const { return texture_.get(); }
  int size() const { return size_; }
  ColormapKind kind() const { return kind_; }

 private:
  GlTexture texture_;
  int size_ = 0;
  ColormapKind kind_ = ColormapKind::viridis;
};

}  // namespace unfurl::render
