#pragma once
/// The colour range a heat map gives a scalar field by default: robust to a few outliers (a pole of
/// Catmull's map, the sharp edge of a shoe last) so that they do not wash out the rest, and honest
/// about what it clips. No GL: the renderer, the command line and the viewer all take it from here.
#include <Eigen/Core>
#include <limits>
#include <optional>

#include "core/analysis/scalar_fields.h"
#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// How a default range is chosen from a field's finite values.
struct RangeRule {
  /// Tukey's fences (Tukey 1977): values more than fence x IQR below the first or above the third
  /// quartile are outliers, left out of the range (which never reaches past the values themselves);
  /// infinity: the whole range.
  double fence = 1.5;
  /// Signed fields: [-m, m] with m the upper fence of |v|.
  bool symmetric = false;
  /// The field's physical minimum (1 for conformal distortion): the range starts there.
  std::optional<double> lower_bound;
};

/// A colour range and the shares of the field it clips.
struct FieldRange {
  double min = 0.0;
  double max = 1.0;
  double below = 0.0;  ///< share (by weight) of the finite values < min, in [0, 1]
  double above = 0.0;  ///< share (by weight) of the finite values > max, in [0, 1]
};

/// The default rule for a field (scalar_fields()): symmetric for diverging fields, starting at the
/// field's lower_bound when it has one, the whole range for categorical fields.
RangeRule default_range_rule(const FieldInfo& info);

/// The weight of each value of a field at `location` on `mesh`: the 3D area of each triangle (#F),
/// or a third of the area of the triangles around each vertex (#V), so that quantiles and clipped
/// shares are shares of the surface.
Eigen::VectorXd field_weights(const TriMesh& mesh, FieldLocation location);

/// The robust range of the finite values of `values` (NaN, infinities and values of weight <= 0
/// ignored) under `rule`, with quartiles weighted by `weights` (same size; empty: all 1). When the
/// fences meet (an IQR of 0: a field constant but for a few values) the range is the whole range;
/// a range narrower than 1e-12 relative is widened to [v - 0.5, v + 0.5] ([-1, 1] when symmetric);
/// no finite value gives [0, 1]. Throws InvalidInput for a negative or NaN fence or mismatched sizes.
FieldRange robust_range(const Eigen::VectorXd& values, const Eigen::VectorXd& weights, const RangeRule& rule = {});

/// The shares (by weight; empty weights: all 1) of the finite values of `values` below lo and above
/// hi, ignoring rounding noise of 1e-9 relative at the ends; for a range the user chose.
FieldRange clip_shares(const Eigen::VectorXd& values, const Eigen::VectorXd& weights, double lo, double hi);

}  // namespace unfurl
