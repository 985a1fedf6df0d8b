#include "core/surface/torus.h"

#include <memory>
#include <numbers>

#include "core/error.h"
#include "core/surface/param_checks.h"

namespace unfurl {

SurfacePtr make_torus(const TorusParams& p) {
  require_positive("torus", "radius", p.radius);
  require_positive("torus", "tube", p.tube);
  if (!(p.tube < p.radius)) throw InvalidInput(error_message("torus", "tube must be smaller than radius"));
  const double R = p.radius, rho = p.tube;
  Profile prof{[R, rho](const Jet& t) { return R + rho * cos(t); }, [rho](const Jet& t) { return rho * sin(t); }, 0,
               2 * std::numbers::pi};
  return std::make_shared<RevolutionSurface>("torus", prof, 0, 2 * std::numbers::pi);
}

}  // namespace unfurl
