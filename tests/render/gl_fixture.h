#pragma once
/// An OSMesa context plus a Renderer for one test, and pixel helpers.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>

#include "render/image.h"
#include "render/osmesa_context.h"
#include "render/renderer.h"

namespace unfurl::render::test {

/// Owns an OsmesaContext of the given size (made current) and a Renderer on it.
struct GlTestContext {
  GlTestContext(int width, int height, int msaa_samples = 4)
      : context(width, height), renderer(RendererOptions{msaa_samples}) {}
  OsmesaContext context;
  Renderer renderer;
};

/// Largest channel difference between two RGB triples (alpha ignored).
inline int rgb_distance(const Rgba8& a, const Rgba8& b) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
  return d;
}

/// A colour in [0, 1] as the 8-bit pixel the framebuffer stores.
inline Rgba8 to_rgba8(const Eigen::Vector3f& c) {
  auto q = [](float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  return {q(c.x()), q(c.y()), q(c.z()), 255};
}

}  // namespace unfurl::render::test
