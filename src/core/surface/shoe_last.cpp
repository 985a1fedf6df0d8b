#include "core/surface/shoe_last.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "core/surface/param_checks.h"

namespace unfurl {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kFlat = 0.6;     // flatness of the sole in the cross-section
constexpr double kThetaA = 1.85;  // slope of theta(v) at the sole centre: the sole band is |theta| <~ 45 deg

// Cross-section height shape Z(theta) in [0, 1]: 0 at the sole centre, flat there (quartic), 1 at the
// top centre line (theta = pi).
Jet section_z(const Jet& c) {
  const Jet a = 1.0 - c;
  return (kFlat * a * a + (1 - kFlat) * a) * (1.0 / (4 * kFlat + 2 * (1 - kFlat)));
}

// C2 quintic smoothstep of (u - a) / (b - a), clamped to [0, 1].
Jet smoothstep5(const Jet& u, double a, double b) {
  if (u.f <= a) return Jet(0.0);
  if (u.f >= b) return Jet(1.0);
  const Jet t = (u - a) * (1.0 / (b - a));
  return t * t * t * (10.0 - 15.0 * t + 6.0 * t * t);
}

// Half-angle reached by the cross-section: an open top line (the ankle opening) over the heel,
// closing over the forefoot until the two sides nearly meet along the top centre line.
Jet theta_max(const Jet& u) { return 0.6 * kPi + (0.37 * kPi) * smoothstep5(u, 0.3, 0.58); }

// Cubic ramp ((t - t0)/(t1 - t0))^3 beyond t0, zero before: C2 at t0.
Jet ramp3(const Jet& u, double t0, double t1) {
  if ((t1 > t0 && u.f <= t0) || (t1 < t0 && u.f >= t0)) return Jet(0.0);
  const Jet s = (u - t0) * (1.0 / (t1 - t0));
  return s * s * s;
}

// 1 along the body, falling linearly to 0 at the heel (u < 0.18) and the toe (u > 0.88): C2 joins.
Jet end_rounding(const Jet& u) {
  if (u.f < 0.18) return 1.0 - pow(1.0 - u * (1 / 0.18), 3);
  if (u.f > 0.88) return 1.0 - pow(1.0 - (1.0 - u) * (1 / 0.12), 3);
  return Jet(1.0);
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
  // theta(v) = a v + (theta_max - a) v^5: monotone, the sole band |v| <= sole_v stays at about 45 deg.
  const Jet tm = theta_max(u);
  const Jet v2 = v * v;
  const Jet theta = kThetaA * v + (tm - kThetaA) * (v2 * v2 * v);
  const Jet s = sin(theta), c = cos(theta);
  // Half width, wider on the medial side (s < 0 maps to +y).
  const Jet w = (0.5 * p_.width_ratio * L * width_norm_) * width_shape(u);
  const Jet y_section = -(w * (s - 0.08 * s * s));
  // Spine: inflare of the toe towards the medial side.
  const Jet y_spine = (0.035 * L) * u * square(sin(kPi * u)) * u;
  // Sole line: heel seat lifted, flat tread around the ball, toe spring.
  const Jet z_sole = (p_.heel_lift * L) * (1.0 - smoothstep5(u, 0.18, 0.6)) + (p_.toe_spring * L) * smoothstep5(u, 0.62, 0.9);
  // top_height is the height of the cross-section's edge (theta = theta_max): the top line of the
  // opening over the heel, the top of the vamp over the forefoot.
  // The depth of the cross-section below the rim shrinks to 0 at both ends (linearly in u), so the
  // sole rounds up into the heel curve and into the toe tip and each end closes at a single point.
  const Jet depth = L * top_height(u) * end_rounding(u);
  const Jet z_rim = z_sole + L * top_height(u);
  const Jet z = z_rim - depth * (1.0 - section_z(c) / section_z(cos(tm)));
  const Jet x = L * station(u);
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
