#pragma once
/// A shoe last (a right foot's form, toe towards +x, z up, medial side towards +y): a C2 surface
/// lofted from cross-sections along a curved spine, closed and rounded at the heel and the toe
/// (Bennis et al. 1991, section 5 and Figure 14). Over the heel the cross-sections are U-shaped
/// and end at the top line of the ankle opening; towards the forefoot they close over the vamp until
/// the two sides nearly meet along the top centre line (where the two side pieces of Figure 14 meet).
///
/// u in [0, 1] runs heel to toe, v in [-1, 1] round each cross-section from the medial top line
/// (v = -1) through the sole (v = 0) to the lateral top line (v = +1). So the C_i. curves
/// (u = u_i) are the cross-sections and the C_.j curves (v = v_j) run from heel to toe.
/// Features: heel seat lifted by `heel_lift`, toe spring rising towards the tip, the sole rounding up
/// into the heel curve and into the toe tip (each end closes at one point, like an ellipsoid's), instep higher than heel and toe, ball width `width_ratio * length` at
/// about 70% of the length, a wider medial side and a toe swinging medially (inflare).
/// Regions: |v| <= sole_v is the sole, v < -sole_v the interior (medial) side, v > sole_v the
/// exterior (lateral) side, as the three pieces of Figure 14.
#include "core/surface/parametric_surface.h"

namespace unfurl {

struct ShoeLastParams {
  double length = 270;          ///< heel to toe, mm; every other size scales with it
  double width_ratio = 0.37;    ///< ball width / length (100 mm at 270 mm)
  double heel_lift = 0.075;     ///< heel seat height above the ball tread / length
  double toe_spring = 0.055;    ///< toe tip height above the ball tread / length
};

enum class LastRegion { Sole, Interior, Exterior };

class ShoeLast : public ParametricSurface {
 public:
  explicit ShoeLast(const ShoeLastParams& p);
  std::string name() const override { return "shoe-last"; }
  ParamDomain domain() const override { return {0, 1, -1, 1, false, false}; }
  JetPoint eval(const Jet& u, const Jet& v) const override;

  /// |v| bounding the sole region (the flat bottom of the cross-sections).
  static constexpr double sole_v = 0.42;
  /// Region of a parameter point (v only; the regions are bands in v).
  static LastRegion region(double v);

 private:
  ShoeLastParams p_;
  double width_norm_ = 1;  // makes the widest cross-section exactly width_ratio * length
};

SurfacePtr make_shoe_last(const ShoeLastParams& p = {});
const char* to_string(LastRegion r);

}  // namespace unfurl
