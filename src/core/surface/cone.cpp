#include "core/surface/cone.h"

#include <cmath>
#include <memory>
#include <numbers>

#include "core/surface/param_checks.h"

namespace unfurl {

double cone_slant(const ConeParams& p) { return p.height / std::cos(p.half_angle_deg * std::numbers::pi / 180); }

SurfacePtr make_cone(const ConeParams& p) {
  require_positive("cone", "height", p.height);
  require_in_range("cone", "half_angle", p.half_angle_deg, 1e-3, 89.9);
  require_in_range("cone", "apex_cut", p.apex_cut, 1e-6, 0.99);
  require_in_range("cone", "sweep", p.sweep_deg, 1e-6, 360);
  const double a = p.half_angle_deg * std::numbers::pi / 180;
  const double H = p.height, sa = std::sin(a), ca = std::cos(a);
  const double slant = cone_slant(p);
  Profile prof{[sa](const Jet& t) { return t * sa; }, [H, ca](const Jet& t) { return H - t * ca; },
               p.apex_cut * slant, slant};
  return std::make_shared<RevolutionSurface>("cone", prof, 0, p.sweep_deg * std::numbers::pi / 180);
}

}  // namespace unfurl
