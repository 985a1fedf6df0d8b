#include "core/surface/sphere.h"

#include <memory>
#include <numbers>

#include "core/surface/param_checks.h"

namespace unfurl {

namespace {
SurfacePtr make_latitude_band(const char* name, const SphereParams& p, double lon0, double lon1) {
  require_positive(name, "radius", p.radius);
  require_in_range(name, "max_latitude", p.max_latitude_deg, 1e-3, 90);
  const double R = p.radius, lat = p.max_latitude_deg * std::numbers::pi / 180;
  Profile prof{[R](const Jet& t) { return R * cos(t); }, [R](const Jet& t) { return R * sin(t); }, -lat, lat};
  return std::make_shared<RevolutionSurface>(name, prof, lon0, lon1);
}
}  // namespace

SurfacePtr make_sphere(const SphereParams& p) { return make_latitude_band("sphere", p, 0, 2 * std::numbers::pi); }

SurfacePtr make_hemisphere(const SphereParams& p) {
  return make_latitude_band("hemisphere", p, -std::numbers::pi / 2, std::numbers::pi / 2);
}

}  // namespace unfurl
