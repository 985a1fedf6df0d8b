#pragma once
/// Offscreen pictures of a flattening for `unfurl render` and the demo gallery: the same renderer
/// as the viewer (unfurl_render), through an OSMesa context.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/flatten/flattening.h"
#include "core/mesh/tri_mesh.h"
#include "core/surface/parametric_surface.h"
#include "core/surface/sampled_grid.h"

namespace unfurl::cli {

/// What to draw: the view (catmull, flat, split, pattern, heat), the heat field for heat views
/// (conformal, area, isometric, dp, dq, gauss), the texture, size and camera.
struct RenderRequest {
  std::string view = "split";
  std::string field = "conformal";
  bool pattern_heat = false;                       ///< pattern view coloured by `field`
  std::optional<std::pair<double, double>> range;  ///< heat colour range (default: robust, from the values)
  std::string texture = "checker";                 ///< checker, stripes, grid, or an image file (PNG/JPEG)
  double square_mm = 0;  ///< texture square size in mm (0: render::default_square of the surface)
  int width = 960, height = 540;
  std::optional<double> yaw, pitch, distance;  ///< degrees, degrees, mm; the mesh is framed from (yaw, pitch)
                                               ///< (default -51.6, 25.8 degrees) unless distance is given
};

/// Heat-field names and what each holds (for help texts).
extern const char* const kHeatFieldHelp;

/// Renders `flat` (and, for catmull/split views, `catmull`, a mesh with the same V and F whose UVs are
/// Catmull's, in mm) and returns the PNG's bytes; `name` (the output) appears in errors.
/// `surface`/`grid` give exact Gaussian curvature for the gauss field. Throws UsageError for an
/// unknown view, field or texture; IoError/GlError/InvalidInput otherwise.
std::string render_png(const Flattening& flat, const std::optional<TriMesh>& catmull, const SampledGrid* grid,
                       const ParametricSurface* surface, const RenderRequest& req, const std::string& name);

/// Throws UsageError (with a did-you-mean) unless `view` is a view name and, for heat, `field` a field
/// name: checked before the flattening, so that a typo costs no time.
void check_view_names(const std::string& view, const std::string& field);

}  // namespace unfurl::cli
