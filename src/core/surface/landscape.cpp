#include "core/surface/landscape.h"

#include <array>
#include <memory>

#include "core/surface/param_checks.h"

namespace unfurl {

namespace {
struct Peak {
  double x, y, height, width;  // centre and width as fractions of the size, height of peak_height
};
// Five peaks of different heights and widths, two of them close together (a saddle between them),
// plus one pit: a deliberately hard, high-curvature surface.
constexpr std::array<Peak, 6> kPeaks = {{{-0.22, -0.18, 1.00, 0.070},
                                         {0.05, -0.02, 0.75, 0.055},
                                         {0.16, 0.10, 0.60, 0.050},
                                         {-0.25, 0.24, 0.55, 0.080},
                                         {0.28, -0.27, 0.45, 0.060},
                                         {0.30, 0.30, -0.30, 0.090}}};
}  // namespace

Landscape::Landscape(const LandscapeParams& p) : p_(p) {
  require_positive("landscape", "size", p.size);
  require_positive("landscape", "peak_height", p.peak_height);
  require_in_range("landscape", "sharpness", p.sharpness, 0.1, 10);
}

ParamDomain Landscape::domain() const { return {-p_.size / 2, p_.size / 2, -p_.size / 2, p_.size / 2, false, false}; }

JetPoint Landscape::eval(const Jet& u, const Jet& v) const {
  const double S = p_.size, A = p_.peak_height;
  Jet h = 0.08 * A * sin(u * (6.283185307179586 / S)) * cos(v * (4.71238898038469 / S));
  for (const Peak& k : kPeaks) {
    const double w = k.width * S / p_.sharpness;
    const Jet dx = u - k.x * S, dy = v - k.y * S;
    h += (k.height * A) * exp(-(dx * dx + dy * dy) * (1.0 / (2 * w * w)));
  }
  return {u, v, h};
}

SurfacePtr make_landscape(const LandscapeParams& p) { return std::make_shared<Landscape>(p); }

}  // namespace unfurl
