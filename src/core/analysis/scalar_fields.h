#pragma once
/// The named scalar fields of a flattening, one value per triangle or per vertex of its mesh: what
/// heat maps show (`unfurl render --view heat:<field>`, the viewer) and what `--face-fields` /
/// `--vertex-fields` export. Each has a documented name, location, range and colour scale, listed
/// by scalar_fields() and in README.md. Undefined values (degenerate triangles) are NaN.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/flatten/flattening.h"
#include "core/surface/parametric_surface.h"
#include "core/surface/sampled_grid.h"

namespace unfurl {

enum class FieldLocation { face, vertex };
/// The colour scale a field wants: sequential, or diverging (signed, centred on 0).
enum class FieldColormap { viridis, diverging };
/// "viridis" or "diverging".
const char* colormap_name(FieldColormap c);

/// One value of a categorical field and its name, for a discrete legend.
struct FieldClass {
  double value = 0.0;
  std::string name;  ///< "elliptic", ...
};

struct FieldInfo {
  std::string name;  ///< "conformal", ...
  FieldLocation location = FieldLocation::face;
  std::string range;  ///< the values it takes and what is ideal, e.g. "[1, inf), 1 = angles kept"
  FieldColormap colormap = FieldColormap::viridis;
  std::string legend;                                    ///< short title for a legend
  std::string doc;                                       ///< one line, with the equation it comes from
  std::optional<std::pair<double, double>> fixed_range;  ///< colour range for categorical fields
  std::optional<double> lower_bound;  ///< physical minimum, where its colour range starts (1 for conformal)
  bool categorical = false;           ///< counts or classes: coloured over their whole range, never clipped
  std::vector<FieldClass> classes;    ///< named values (point_class, flipped): a discrete legend
};

/// Every field, in a stable order.
const std::vector<FieldInfo>& scalar_fields();
/// The field called `name`; InvalidInput listing the known names otherwise.
const FieldInfo& find_field(const std::string& name);

/// Where a field's values come from: the flattening, and, for the exact curvature fields, the
/// sampled parametric surface it was assembled from (mesh V = the grid's welded points).
struct FieldSource {
  const Flattening* flat = nullptr;
  const SampledGrid* grid = nullptr;
  const ParametricSurface* surface = nullptr;
};

/// The values of field `name` on src.flat's mesh: #F values for face fields, #V for vertex fields.
/// Throws InvalidInput naming the field when what it needs is missing (UVs, a per-curve error), and
/// what the discrete curvature estimates throw on a mesh they cannot measure (degenerate triangles).
Eigen::VectorXd compute_field(const std::string& name, const FieldSource& src);

/// The discrete estimate of vertex field `name` (gauss, mean, k1, k2, point_class) on a triangle mesh,
/// #V values, NaN on boundary vertices: the values compute_field gives for a mesh without its
/// parametric surface. Throws InvalidInput for an unknown name or a face field, and what the estimates
/// throw on a mesh they cannot measure (degenerate triangles).
Eigen::VectorXd mesh_vertex_field(const std::string& name, const TriMesh& mesh);

/// The name of the isoline field that is not one of scalar_fields(): the geodesic distance from a curve
/// or from vertices (`unfurl curve isolines --from`, the viewer's selected initial curve).
inline const std::string kDistanceField = "distance";

/// The fields whose isolines `unfurl curve isolines` and the viewer draw: kDistanceField, then the
/// vertex fields of scalar_fields() in order.
std::vector<std::string> isoline_field_names();

/// The names of the fields at `location` that src can give (in scalar_fields() order): distortion
/// fields need UVs, cr a per-curve error; vertex fields are exact with a grid and its surface and
/// discrete estimates otherwise.
std::vector<std::string> available_fields(const FieldSource& src, FieldLocation location);

}  // namespace unfurl
