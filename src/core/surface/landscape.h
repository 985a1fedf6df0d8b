#pragma once
/// A landscape height field x(u,v) = (u, v, h(u,v)) over a square of side `size`, with a gentle
/// undulation and several sharp Gaussian peaks of different heights and widths: a high-curvature
/// free-form test surface like the landscape of Azariadis and Sapidis 2005, Fig. 4.
#include "core/surface/parametric_surface.h"

namespace unfurl {

struct LandscapeParams {
  double size = 200;        ///< side of the square domain, mm (u, v in [-size/2, size/2])
  double peak_height = 40;  ///< height of the tallest peak, mm
  double sharpness = 1;     ///< > 1 narrows every peak (widths divided by it)
};

class Landscape : public ParametricSurface {
 public:
  explicit Landscape(const LandscapeParams& p);
  std::string name() const override { return "landscape"; }
  ParamDomain domain() const override;
  JetPoint eval(const Jet& u, const Jet& v) const override;

 private:
  LandscapeParams p_;
};

/// Throws InvalidInput for non-positive or non-finite parameters.
SurfacePtr make_landscape(const LandscapeParams& p = {});

}  // namespace unfurl
