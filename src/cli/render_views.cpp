#include "cli/render_views.h"

#include <cmath>
#include <numbers>

#include "cli/cli_args.h"
#include "core/analysis/affine_distortion.h"
#include "core/error.h"
#include "core/mesh/topology.h"
#include "core/surface/fundamental_forms.h"
#include "render/image.h"
#include "render/osmesa_context.h"
#include "render/scene.h"

namespace unfurl::cli {

const char* const kHeatFieldHelp =
    "heat fields (per triangle unless noted): conformal = d_p/d_q, area = log2(d_p d_q) (diverging,\n"
    "0 = area kept), isometric = max(d_p, 1/d_q), dp, dq (Azariadis eqs. 33-34), gauss = Gaussian\n"
    "curvature K in 1/mm^2 per vertex (built-in surfaces, exact from the fundamental forms), cr = Bennis'\n"
    "per-curve error (Cr, eq. 1, or C(C_i.) for relax) of the curve closing each strip";

namespace {
using namespace unfurl::render;

struct Field {
  MeshFields fields;
  HeatStyle style;
};

Field heat_field(const Flattening& f, const SampledGrid* grid, const ParametricSurface* surface,
                 const std::string& name) {
  Field out;
  HeatStyle& h = out.style;
  if (name == "gauss") {
    if (!grid || !surface) throw UsageError("--view heat:gauss needs a built-in surface");
    const Eigen::VectorXi weld = grid_weld_map(*grid);
    Eigen::VectorXd K(f.mesh.num_vertices());
    for (int i = 0; i < grid->nu; ++i)
      for (int j = 0; j < grid->nv; ++j)
        K[weld[grid->index(i, j)]] = gaussian_curvature(fundamental_forms(*surface, grid->u[i], grid->v[j]));
    out.fields.vertex_scalar = K;
    h.location = ScalarLocation::vertex;
    h.colormap = ColormapKind::diverging;
    h.center_zero = true;
    h.title = "K 1/mm2";
    return out;
  }
  if (name == "cr") {
    if (f.curve_error.size() != f.mesh.num_faces())
      throw UsageError("--view heat:cr needs a piecewise grid method (revolution, geodesic, relax)");
    out.fields.face_scalar = f.curve_error;
    h.location = ScalarLocation::face;
    h.title = "curve err";
    return out;
  }
  const AffineDistortion d = affine_distortion(f.mesh);
  Eigen::VectorXd v(f.mesh.num_faces());
  for (int t = 0; t < f.mesh.num_faces(); ++t) {
    const double p = d.dp[t], q = d.dq[t];
    double x = NAN;
    if (d.flag[t] != 2) {
      if (name == "conformal") x = p / q;
      else if (name == "area") x = std::log2(p * q);
      else if (name == "isometric") x = std::max(p, 1 / q);
      else if (name == "dp") x = p;
      else if (name == "dq") x = q;
      else throw UsageError("--view heat:" + name + ": unknown field (conformal, area, isometric, dp, dq, gauss, cr)");
    }
    v[t] = x;
  }
  out.fields.face_scalar = v;
  h.location = ScalarLocation::face;
  h.colormap = name == "area" ? ColormapKind::diverging : ColormapKind::viridis;
  h.center_zero = name == "area";
  h.title = name == "area" ? "log2 area" : name;
  return out;
}

std::vector<Segment3> seam_segments(const TriMesh& m) {
  std::vector<Segment3> s;
  const MatrixX2i E = seam_edges(m);
  for (Eigen::Index e = 0; e < E.rows(); ++e)
    s.push_back({m.V.row(E(e, 0)).transpose(), m.V.row(E(e, 1)).transpose()});
  return s;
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

void render_png(const Flattening& flat, const std::optional<TriMesh>& catmull, const SampledGrid* grid,
                const ParametricSurface* surface, const RenderRequest& req, const std::string& out_png) {
  const ViewMode mode = parse_view(req.view);
  if ((mode == ViewMode::catmull || mode == ViewMode::split) && !catmull)
    throw UsageError("--view " + req.view + " needs Catmull's parameter coordinates (a built-in surface)");
  OsmesaContext ctx(req.width, req.height);
  Renderer renderer;
  Field field;
  if (mode == ViewMode::heat) field = heat_field(flat, grid, surface, req.field);
  field.fields.piece = flat.piece;
  MeshBuffers flat_buf(flat.mesh, field.fields);
  std::optional<MeshBuffers> cat_buf;
  if (catmull) cat_buf.emplace(*catmull);
  const std::vector<Segment3> seams = seam_segments(flat.mesh);
  std::optional<LineBuffers> seam_buf;
  if (!seams.empty()) seam_buf.emplace(seams);
  std::optional<ImageTexture> image;

  Scene scene;
  scene.mode = mode;
  scene.flat = &flat_buf;
  scene.catmull = cat_buf ? &*cat_buf : nullptr;
  scene.seams = seam_buf ? &*seam_buf : nullptr;
  scene.texture.square = req.square_mm;
  scene.catmull_square = req.square_mm;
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
  const double aspect = mode == ViewMode::split ? 0.5 * req.width / req.height : double(req.width) / req.height;
  const double deg = std::numbers::pi / 180;
  scene.camera = OrbitCamera::framing(flat_buf.bounds(), aspect, req.yaw.value_or(-0.9 / deg) * deg,
                                      req.pitch.value_or(0.45 / deg) * deg);
  if (req.distance) scene.camera.distance = *req.distance;
  scene.pattern_camera = PatternCamera::framing(flat_buf.uv_bounds(), double(req.width) / req.height);
  scene.flat_label = flat.method;
  write_png(render_to_image(ctx, renderer, scene), out_png);
}

}  // namespace unfurl::cli
