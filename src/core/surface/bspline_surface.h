#pragma once
/// A tensor-product B-spline surface, polynomial or rational (NURBS), from its degrees, knots, poles
/// and weights, evaluated with its first and second partial derivatives by the derivatives of the
/// basis functions (Piegl and Tiller 1997, The NURBS Book, algorithms A2.1, A2.3 and A4.4), so that a
/// CAD face samples at the rate of the built-ins without a per-point call into Open CASCADE.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/mesh/tri_mesh.h"
#include "core/surface/parametric_surface.h"

namespace unfurl {

struct BSplineSurfaceData {
  int degree_u = 3, degree_v = 3;
  std::vector<double> knots_u, knots_v;  ///< flat knot vectors (multiplicities repeated): #poles + degree + 1
  int poles_u = 0, poles_v = 0;
  MatrixX3d poles;                       ///< poles_u * poles_v x 3, row a * poles_v + b, mm
  Eigen::VectorXd weights;               ///< empty (polynomial) or one per pole, all > 0
};

class BSplineSurface : public ParametricSurface {
 public:
  /// Throws InvalidInput naming `name` for degrees outside 1..25, knot vectors of the wrong length
  /// or decreasing, a pole count that disagrees, or a weight that is not positive.
  BSplineSurface(std::string name, BSplineSurfaceData data, ParamDomain domain);
  std::string name() const override { return name_; }
  ParamDomain domain() const override { return domain_; }
  JetPoint eval(const Jet& u, const Jet& v) const override;
  /// x and its partial derivatives to second order at (u, v) (clamped to the knot range).
  SurfaceDerivatives evaluate(double u, double v) const;

 private:
  std::string name_;
  BSplineSurfaceData d_;
  Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor> pw_;  ///< homogeneous poles (w x, w y, w z, w)
  bool rational_ = false;
  ParamDomain domain_;
};

}  // namespace unfurl
