#include "flatten_job.h"

#include <chrono>

#include "core/error.h"
#include "core/flatten/catmull.h"
#include "core/flatten/methods.h"
#include "core/io/mesh_file.h"
#include "core/surface/builtin_surfaces.h"
#include "planar_projection.h"

namespace unfurl::viewer {

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::shared_ptr<const LoadedSource> load_source(const FlattenInput& in) {
  if (in.reuse && ((in.surface && in.reuse->requested == in.surface) ||
                   (!in.surface && !in.reuse->spec && in.reuse->mesh_path == in.mesh_path))) {
    return in.reuse;
  }
  auto s = std::make_shared<LoadedSource>();
  if (in.surface) {
    s->spec = *in.surface;
    s->requested = *in.surface;
    s->surface = make_builtin_surface(in.surface->name, in.surface->params);
    auto [nu, nv] = builtin_default_grid(in.surface->name);
    if (in.surface->nu > 0) nu = in.surface->nu;
    if (in.surface->nv > 0) nv = in.surface->nv;
    s->spec->nu = nu;
    s->spec->nv = nv;
    s->grid = sample_grid(*s->surface, nu, nv);
    s->catmull = flatten_catmull(*s->grid).mesh;
    s->catmull_label = "Catmull";
    s->description = in.surface->name + " " + std::to_string(nu) + " x " + std::to_string(nv);
  } else {
    if (in.mesh_path.empty()) throw InvalidInput(error_message("viewer", "no surface and no mesh file given"));
    s->mesh_path = in.mesh_path;
    s->mesh = read_mesh(in.mesh_path);
    s->catmull = *s->mesh;
    set_planar_projection_uv(s->catmull);
    s->catmull_label = "projection";
    s->description = in.mesh_path;
  }
  return s;
}

FlattenOutput run_flatten_job(const FlattenInput& in, Progress* progress) {
  FlattenOutput out;
  out.list = in.pieces;
  out.method = in.method;
  out.source = load_source(in);
  const LoadedSource& src = *out.source;
  const MethodInfo& info = find_method(in.method);
  const auto t0 = std::chrono::steady_clock::now();
  if (!src.grid) {
    try {
      out.flat = flatten_mesh(*src.mesh, in.method);
    } catch (const InvalidInput& e) {
      // Shown, not fatal: the mesh is displayed with its projection on both sides.
      out.warning = e.what();
      out.flat.method = "projection";
      out.flat.mesh = src.catmull;
      out.flat.piece = Eigen::VectorXi::Zero(src.catmull.num_faces());
      out.flat.num_pieces = 1;
    }
  } else if (!info.pieces) {
    out.flat = flatten_grid(*src.grid, in.method);
  } else {
    RelaxOptions relax = in.relax;
    relax.progress = progress;
    const DevelopFn develop = develop_function(in.method, relax);
    std::vector<double> times;  // one per develop call = one per piece (the probe sizes candidates)
    const DevelopFn timed = [&](const SampledGrid& g, const InitialCurve& c, const QuadMask& m, const GrowOptions& o) {
      const auto t = std::chrono::steady_clock::now();
      GridPiece p = develop(g, c, m, o);
      times.push_back(ms_since(t));
      return p;
    };
    out.pieces = flatten_pieces(*src.grid, timed, pieces_options(in.pieces, progress), probe_function(in.method));
    out.flat = assemble_flattening(*src.grid, out.pieces, in.method);
    const std::vector<DistortionSummary> summaries =
        out.flat.num_pieces > 0 ? summarize_pieces(out.flat.mesh, out.flat.piece, out.flat.num_pieces)
                                : std::vector<DistortionSummary>{};
    for (size_t k = 0; k < out.pieces.size(); ++k) {
      const GridPiece& p = out.pieces[k];
      PieceStats st;
      st.figures = out.flat.piece_figures[k];
      st.metric = summarize_curve_metric(p.curve_metric);
      st.automatic = k >= in.pieces.specs.size();
      if (k < summaries.size()) st.distortion = summaries[k];
      st.ms = k < times.size() ? times[k] : 0.0;
      out.stats.push_back(std::move(st));
    }
  }
  out.ms = ms_since(t0);
  if (progress) progress->fraction = 1.0;
  return out;
}

}  // namespace unfurl::viewer
