#pragma once
/// First and second fundamental forms, Gaussian and mean curvature, principal curvatures and the
/// classification of surface points (Azariadis and Sapidis 2005, equations 1-8).
#include <Eigen/Core>

#include "core/surface/parametric_surface.h"

namespace unfurl {

/// Coefficients E, F, G (eq. 2) and L, M, N (eq. 5, with the unit normal of surface_normal.h).
struct FundamentalForms {
  double E = 0, F = 0, G = 0;
  double L = 0, M = 0, N = 0;
};

/// Fundamental forms at (u,v), computed exactly from the surface's derivatives. At a parametric
/// singularity (EG - F^2 = 0) they are taken at regular_parameter(u,v), so curvature stays finite.
FundamentalForms fundamental_forms(const ParametricSurface& s, double u, double v);
/// Same, from derivatives already at hand.
FundamentalForms fundamental_forms(const SurfaceDerivatives& d);

/// K = (LN - M^2) / (EG - F^2), eq. 8, in 1/mm^2.
double gaussian_curvature(const FundamentalForms& f);
/// H = (EN + GL - 2FM) / (2(EG - F^2)), eq. 7, in 1/mm; sign follows the normal x_u x x_v.
double mean_curvature(const FundamentalForms& f);
/// kappa_1 >= kappa_2, the roots of kappa^2 - 2H kappa + K = 0 (eq. 6).
Eigen::Vector2d principal_curvatures(const FundamentalForms& f);

enum class PointClass { Elliptic, Hyperbolic, Parabolic, Flat };
/// Elliptic (LN - M^2 > 0), hyperbolic (< 0), parabolic (= 0, second form not zero) or flat
/// (L = M = N = 0), section 2.1, decided on the principal curvatures so that the answer does not
/// depend on the parameterisation (it stays right where x_u or x_v nearly vanishes, as at a pole):
/// flat when max |kappa| <= tol (1/mm), parabolic when min |kappa| <= tol * max |kappa|.
PointClass classify_point(const FundamentalForms& f, double tol = 1e-9);
const char* to_string(PointClass c);

}  // namespace unfurl
