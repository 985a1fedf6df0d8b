#include "render/colormap.h"

#include <algorithm>
#include <cmath>

#include "render/gl_context.h"

namespace unfurl::render {

namespace {

// matplotlib viridis, entries 0, 17, 34, ..., 255 of the 256-entry table, rounded to 8 bits.
constexpr Rgb8 kViridis[] = {
    {68, 1, 84},    {72, 26, 108},  {71, 47, 125},  {65, 68, 135},  {57, 86, 140},  {49, 104, 142},
    {42, 120, 142}, {35, 136, 142}, {31, 152, 139}, {34, 168, 132}, {53, 183, 121}, {84, 197, 104},
    {122, 209, 81}, {165, 219, 54}, {210, 226, 27}, {253, 231, 37},
};

// Google turbo, entries 0, 17, 34, ..., 255 of the 256-entry table, rounded to 8 bits.
constexpr Rgb8 kTurbo[] = {
    {48, 18, 59},   {65, 67, 167},  {71, 113, 233}, {62, 155, 254}, {34, 197, 226}, {26, 228, 182},
    {70, 248, 132}, {136, 255, 78}, {185, 246, 53}, {225, 221, 55}, {250, 186, 57}, {253, 141, 39},
    {240, 91, 18},  {214, 53, 6},   {175, 24, 1},   {122, 4, 3},
};

// ColorBrewer RdBu, 11 classes, reversed so that low values are blue and high values red.
constexpr Rgb8 kDiverging[] = {
    {5, 48, 97},     {33, 102, 172},  {67, 147, 195}, {146, 197, 222}, {209, 229, 240}, {247, 247, 247},
    {253, 219, 199}, {244, 165, 130}, {214, 96, 77},  {178, 24, 43},   {103, 0, 31},
};

}  // namespace

std::span<const Rgb8> colormap_table(ColormapKind kind) {
  switch (kind) {
    case ColormapKind::viridis:
      return kViridis;
    case ColormapKind::turbo:
      return kTurbo;
    case ColormapKind::diverging:
      return kDiverging;
  }
  return kViridis;
}

std::string_view colormap_name(ColormapKind kind) {
  switch (kind) {
    case ColormapKind::viridis:
      return "viridis";
    case ColormapKind::turbo:
      return "turbo";
    case ColormapKind::diverging:
      return "diverging";
  }
  return "viridis";
}

Eigen::Vector3f colormap_color(ColormapKind kind, double t) {
  const std::span<const Rgb8> table = colormap_table(kind);
  if (!(t >= 0.0)) t = 0.0;  // also catches NaN
  t = std::min(t, 1.0);
  const double x = t * static_cast<double>(table.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(x), table.size() - 2);
  const double f = x - static_cast<double>(i);
  Eigen::Vector3f c;
  for (int k = 0; k < 3; ++k) {
    c[k] = static_cast<float>(((1.0 - f) * table[i][k] + f * table[i + 1][k]) / 255.0);
  }
  return c;
}

ColormapTexture::ColormapTexture(ColormapKind kind) : kind_(kind) {
  const std::span<const Rgb8> table = colormap_table(kind);
  size_ = static_cast<int>(table.size());
  texture_ = GlTexture::create();
  glBindTexture(GL_TEXTURE_1D, texture_.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB8, size_, 0, GL_RGB, GL_UNSIGNED_BYTE, table.data());
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_1D, 0);
  check_gl_error("ColormapTexture(" + std::string(colormap_name(kind)) + ")");
}

}  // namespace unfurl::render
