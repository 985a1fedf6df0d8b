#include "cli/render_views.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cli/cli_args.h"
#include "cli/parse/did_you_mean.h"
#include "core/analysis/scalar_fields.h"
#include "core/error.h"
#include "core/mesh/topology.h"
#include "core/surface/fundamental_forms.h"
#include "render/field_style.h"
#include "render/hud.h"
#include "render/image.h"
#include "render/osmesa_context.h"
#include "render/scene.h"

namespace unfurl::cli {

const char* const kHeatFieldHelp =
    "heat fields (README.md, \"Fields\"): per triangle conformal = d_p/d_q, area = log2(d_p d_q)\n"
    "(diverging, 0 = area kept), isometric = max(d_p, 1/d_q), dp, dq (Azariadis eqs. 33-34),\n"
    "symmetric_dirichlet, edge_error, flipped, piece, cr = Bennis' per-curve error (Cr, eq. 1, or\n"
    "C(C_i.) for relax) of the curve closing each strip; per vertex (built-in surfaces, exact from the\n"
    "fundamental forms) gauss = K in 1/mm^2, mean = H in 1/mm, point_class (-1 hyperbolic, 0 parabolic\n"
    "or flat, 1 elliptic)";

namespace {
using namespace unfurl::render;

struct Field {
  MeshFields fields;
  HeatStyle style;
};

Field heat_field(const Flattening& f, const SampledGrid* grid, const ParametricSurface* surface,
                 const std::string& name) {
  const FieldInfo* info = nullptr;
  for (const FieldInfo& fi : scalar_fields())
    if (fi.name == name) info = &fi;
  if (!info) {
    std::string known;
    std::vector<std::string> names;
    for (const FieldInfo& fi : scalar_fields()) {
      known += (known.empty() ? "" : ", ") + fi.name;
      names.push_back(fi.name);
    }
    throw UsageError("--view heat:" + name + ": unknown field" + did_you_mean(name, names) + " (" + known + ")");
  }
  const FieldSource src{&f, grid, surface};
  const std::vector<std::string> ok = available_fields(src, info->location);
  if (std::find(ok.begin(), ok.end(), name) == ok.end()) {
    if (name == "cr") throw UsageError("--view heat:cr needs a piecewise grid method (revolution, geodesic, relax)");
    if (info->location == FieldLocation::vertex) throw UsageError("--view heat:" + name + " needs a built-in surface");
    throw UsageError("--view heat:" + name + " needs texture coordinates");
  }
  Field out;
  const Eigen::VectorXd v = compute_field(name, src);
  HeatStyle& h = out.style;
  if (info->location == FieldLocation::vertex) {
    out.fields.vertex_scalar = v;
    h.location = ScalarLocation::vertex;
  } else {
    out.fields.face_scalar = v;
    h.location = ScalarLocation::face;
  }
  apply_field_style(*info, h);
  return out;
}

ViewMode parse_view(const std::string& v) {
  if (v == "catmull") return ViewMode::catmull;
  if (v == "flat") return ViewMode::flat;
  if (v == "split") return ViewMode::split;
  if (v == "pattern") return ViewMode::pattern;
  if (v == "heat") return ViewMode::heat;
  throw UsageError("--view: '" + v + "' is not catmull, flat, split, pattern or heat:<field>");
}
}  // namespace

std::string render_png(const Flattening& flat, const std::optional<TriMesh>& catmull, const SampledGrid* grid,
                       const ParametricSurface* surface, const RenderRequest& req, const std::string& out_png) {
  const ViewMode mode = parse_view(req.view);
  if ((mode == ViewMode::catmull || mode == ViewMode::split) && !catmull)
    throw UsageError("--view " + req.view +
                     " needs Catmull's parameter coordinates, which only a built-in or formula surface not cut by --cuts has; "
                     "use --view flat or pattern");
  OsmesaContext ctx(req.width, req.height);
  Renderer renderer;
  Field field;
  if (mode == ViewMode::heat || req.pattern_heat) field = heat_field(flat, grid, surface, req.field);
  if (req.range) {
    field.style.auto_range = false;
    field.style.min = req.range->first;
    field.style.max = req.range->second;
  }
  field.fields.piece = flat.piece;
  const TriMesh flat_mesh = assembled_mesh(flat);
  MeshBuffers flat_buf(flat_mesh, field.fields);
  std::optional<MeshBuffers> cat_buf;
  if (catmull) cat_buf.emplace(*catmull);
  const std::vector<Segment3> seams = seam_segments(flat_mesh);
  std::optional<LineBuffers> seam_buf;
  if (!seams.empty()) seam_buf.emplace(seams);
  std::optional<ImageTexture> image;

  Scene scene;
  scene.mode = mode;
  scene.flat = {PlacedMesh{&flat_buf}};
  scene.catmull = cat_buf ? &*cat_buf : nullptr;
  scene.seams = seam_buf ? &*seam_buf : nullptr;
  // By default about 12 squares across the surface (mm), or across the UV layout when the flat
  // coordinates are not in mm (a mesh's own texture coordinates); the same square on both halves.
  double square = req.square_mm;
  if (!(square > 0)) {
    square = default_square(flat.uv_scale_is_physical ? flat_buf.bounds().sizes().maxCoeff()
                                                      : flat_buf.uv_bounds().sizes().maxCoeff());
  }
  scene.texture.square = square;
  scene.catmull_square = square;
  if (req.texture == "checker") {
    scene.texture.kind = TextureKind::checker;
  } else if (req.texture == "stripes") {
    scene.texture.kind = TextureKind::stripes;
  } else if (req.texture == "grid") {
    scene.texture.kind = TextureKind::grid;
  } else {
    image.emplace(ImageTexture::load(req.texture));
    scene.texture.kind = TextureKind::image;
    scene.texture.image = &*image;
  }
  scene.heat = field.style;
  scene.pattern_heat = req.pattern_heat;
  const double aspect = mode == ViewMode::split ? 0.5 * req.width / req.height : double(req.width) / req.height;
  const double deg = std::numbers::pi / 180;
  scene.camera = OrbitCamera::framing(flat_buf.bounds(), aspect, req.yaw.value_or(-0.9 / deg) * deg,
                                      req.pitch.value_or(0.45 / deg) * deg);
  if (req.distance) scene.camera.distance = *req.distance;
  scene.pattern_camera = frame_pattern(scene, flat_buf.uv_bounds(), req.width, req.height);
  scene.flat_label = flat.method;
  return png_bytes(render_to_image(ctx, renderer, scene), out_png);
}

void check_view_names(const std::string& view, const std::string& field) {
  require_known("--view", "view", view, {"split", "catmull", "flat", "pattern", "heat"});
  if (view != "heat") return;
  std::vector<std::string> names;
  for (const FieldInfo& fi : scalar_fields()) names.push_back(fi.name);
  require_known("--view heat:" + field, "field", field, names);
}

}  // namespace unfurl::cli
