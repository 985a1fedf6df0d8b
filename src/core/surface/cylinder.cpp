#include "core/surface/cylinder.h"

#include <memory>
#include <numbers>

#include "core/surface/param_checks.h"

namespace unfurl {

SurfacePtr make_cylinder(const CylinderParams& p) {
  require_positive("cylinder", "radius", p.radius);
  require_positive("cylinder", "height", p.height);
  require_in_range("cylinder", "sweep", p.sweep_deg, 1e-6, 360);
  const double R = p.radius;
  Profile prof{[R](const Jet&) { return Jet(R); }, [](const Jet& t) { return t; }, 0, p.height};
  return std::make_shared<RevolutionSurface>("cylinder", prof, 0, p.sweep_deg * std::numbers::pi / 180);
}

}  // namespace unfurl
