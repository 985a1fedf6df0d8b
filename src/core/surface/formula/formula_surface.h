#pragma once
/// A parametric surface given by formulas (surface_formula.h), evaluated as one compact program over
/// jets: x, y, z and their exact first and second derivatives in one pass, so the fundamental forms,
/// curvatures and the Bennis methods are as exact as on the built-ins (Azariadis and Sapidis 2005,
/// eqs. 1-8, need x_u, x_v, x_uu, x_uv, x_vv).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/surface/formula/formula_program.h"
#include "core/surface/formula/surface_formula.h"
#include "core/surface/parametric_surface.h"

namespace unfurl {

/// How the two ends of a parameter direction meet, decided from samples of the ends.
enum class FormulaSeam {
  open,      ///< apart
  periodic,  ///< x(u0, v) = x(u1, v): closed, welded
  flipped,   ///< x(u0, v) = x(u1, v0 + v1 - v): a Moebius band, non-orientable
};

/// A parameter of a formula surface with its value (the default or the --param override).
struct FormulaParam {
  std::string name;
  double value = 0;
  double default_value = 0;
};

class FormulaSurface : public ParametricSurface {
 public:
  FormulaSurface(std::string name, FormulaProgram program, ParamDomain domain, std::vector<FormulaParam> params,
                 std::optional<std::pair<int, int>> grid);
  std::string name() const override { return name_; }
  ParamDomain domain() const override { return domain_; }
  JetPoint eval(const Jet& u, const Jet& v) const override;

  const std::vector<FormulaParam>& params() const { return params_; }
  /// The grid of the `grid =` statement, else 65 x 65.
  std::pair<int, int> default_grid() const { return grid_.value_or(std::pair{65, 65}); }
  FormulaSeam seam_u() const { return seam_u_; }
  FormulaSeam seam_v() const { return seam_v_; }
  /// Non-orientability in words (one line), or "" for an orientable surface.
  std::string orientation_note() const;
  const FormulaProgram& program() const { return program_; }

 private:
  std::string name_;
  FormulaProgram program_;
  ParamDomain domain_;
  std::vector<FormulaParam> params_;
  std::optional<std::pair<int, int>> grid_;
  FormulaSeam seam_u_ = FormulaSeam::open, seam_v_ = FormulaSeam::open;
};

/// Compiles a surface formula: parameters (defaults, overridden by `params`), x, y, z and the domain
/// (`domain_text` "U0:U1, V0:V1", from --domain, replaces the formula's own; its errors name
/// "--domain"). Throws FormulaError for a fault in a formula (with its column), InvalidInput for a
/// missing or empty domain or a --param that names no parameter of the formula (listing them).
/// Names given by `params` that the formula uses but does not declare are parameters too.
std::shared_ptr<const FormulaSurface> make_formula_surface(const SurfaceFormula& f,
                                                           const std::map<std::string, double>& params = {},
                                                           const std::optional<std::string>& domain_text = {});

}  // namespace unfurl
