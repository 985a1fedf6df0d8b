#include "core/surface/shoe_last.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "core/surface/param_checks.h"

namespace unfurl {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kThetaMax = 0.6 * kPi;  // cross-section half-angle: sides lean in above the ball
constexpr double kFlat = 0.6;            // flatness of the sole in the cross-section

// Cross-section height shape Z(theta): 0 at the sole centre, flat there (quartic), rising on the sides.
Jet section_z(const Jet& c) {
  const Jet a = 1.0 - c;
  return kFlat * a * a + (1 - kFlat) * a;
}
double section_z_max() {
  const double a = 1 - std::cos(kThetaMax);
  return kFlat * a * a + (1 - kFlat) * a;
}

// Cubic ramp ((t - t0)/(t1 - t0))^3 beyond t0, zero before: C2 at t0.
Jet ramp3(const Jet& u, double t0, double t1) {
  if ((t1 > t0 && u.f <= t0) || (t1 < t0 && u.f >= t0)) return Jet(0.0);
  const Jet s = (u - t0) * (1.0 / (t1 - t0));
  return s * s * s;
}

// Station along the length, heel (0) to toe (1): zero slope at both ends so the ends round off.
Jet station(const Jet& u) {
  const double alpha = 0.25;
  return alpha * 0.5 * (1.0 - cos(kPi * u)) + (1 - alpha) * (u - sin(2 * kPi * u) * (1 / (2 * kPi)));
}

// Half-width shape (max normalised later): narrow heel, widest near the ball, rounded toe.
Jet width_shape(const Jet& u) { return sin(kPi * u) * (0.62 + 1.55 * u - 1.35 * u * u); }

// Height of the top line above the sole, as a fraction of the length.
Jet top_height(const Jet& u) {
  // 0.27 at the heel, ~0.30 over the instep, ~0.11 at the toe, lowered into a rounded tip.
  const Jet base = 0.27 + 0.16 * u - 0.42 * u * u + 0.10 * u * u * u;
  return base * (1.0 - 0.45 * ramp3(u, 0.82, 1.0));
}
}  // namespace

ShoeLast::ShoeLast(const ShoeLastParams& p) : p_(p) {
  require_positive("shoe-last", "length", p.length);
  require_in_range("shoe-last", "width_ratio", p.width_ratio, 0.1, 0.8);
  require_in_range("shoe-last", "heel_lift", p.heel_lift, 0, 0.3);
  require_in_range("shoe-last", "toe_spring", p.toe_spring, 0, 0.2);
  double m = 0;
  for (int k = 0; k <= 2000; ++k) m = std::max(m, width_shape(Jet(k / 2000.0)).f);
  width_norm_ = 1 / m;
}

JetPoint ShoeLast::eval(const Jet& u, const Jet& v) const {
  const double L = p_.length;
  const Jet theta = kThetaMax * v;
  const Jet s = sin(theta), c = cos(theta);
  // Half width, wider on the medial side (s < 0 maps to +y).
  const Jet w = (0.5 * p_.width_ratio * L * width_norm_) * width_shape(u);
  const Jet y_section = -(w * (s - 0.08 * s * s));
  // Spine: inflare of the toe towards the medial side.
  const Jet y_spine = (0.035 * L) * u * square(sin(kPi * u)) * u;
  // Sole line: heel seat lifted, flat tread around the ball, toe spring.
  const Jet z_sole = (p_.heel_lift * L) * ramp3(u, 0.6, 0.0) + (p_.toe_spring * L) * ramp3(u, 0.72, 1.0);
  const Jet h = (L / section_z_max()) * top_height(u);
  const Jet z = z_sole + h * section_z(c);
  // Heel curve: the back of the heel bulges backwards at mid height.
  const Jet x = L * station(u) - (0.02 * L) * pow(1.0 - u, 4) * s * s;
  return {x, y_spine + y_section, z};
}

LastRegion ShoeLast::region(double v) {
  if (v < -sole_v) return LastRegion::Interior;
  if (v > sole_v) return LastRegion::Exterior;
  return LastRegion::Sole;
}

SurfacePtr make_shoe_last(const ShoeLastParams& p) { return std::make_shared<ShoeLast>(p); }

const char* to_string(LastRegion r) {
  switch (r) {
    case LastRegion::Sole: return "sole";
    case LastRegion::Interior: return "interior";
    case LastRegion::Exterior: return "exterior";
  }
  return "?";
}

}  // namespace unfurl
