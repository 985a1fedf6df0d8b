#include "flatten_job.h"

#include <chrono>
#include <utility>

#include "cli/parse/memory_check.h"
#include "core/cad/cad_file_name.h"
#ifdef UNFURL_HAVE_CAD
#include "core/cad/flatten_cad.h"
#include "core/cad/join_faces.h"
#include "core/cad/read_cad_model.h"
#endif
#include "core/error.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/grid/catmull.h"
#include "core/flatten/memory_estimate.h"
#include "core/flatten/registry.h"
#include "core/io/mesh_file.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/formula/formula_surface.h"
#include "core/surface/regular_samples.h"
#include "planar_projection.h"

namespace unfurl::viewer {

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

SurfacePtr make_spec_surface(const SurfaceSpec& spec) {
  if (spec.formula.empty()) return make_builtin_surface(spec.name, spec.params);
  return make_formula_surface(parse_surface_formula(spec.formula, "formula", true), spec.params,
                              spec.domain.empty() ? std::nullopt : std::optional(spec.domain));
}

std::pair<int, int> spec_grid(const SurfaceSpec& spec, const ParametricSurface& surface) {
  auto [nu, nv] = spec.formula.empty() ? builtin_default_grid(spec.name)
                                       : static_cast<const FormulaSurface&>(surface).default_grid();
  if (spec.nu > 0) nu = spec.nu;
  if (spec.nv > 0) nv = spec.nv;
  return {nu, nv};
}

std::string LoadedSource::curve_key() const {
  if (!spec) return mesh_path + " in " + length_unit_name(mesh_units);
  std::string key = description + " " + spec->formula + " " + spec->domain;
  for (const auto& [k, v] : spec->params) key += " " + k + "=" + std::to_string(v);
  return key;
}

std::shared_ptr<const LoadedSource> load_source(const FlattenInput& in) {
  if (in.reuse && ((in.surface && in.reuse->requested == in.surface) ||
                   (!in.surface && !in.reuse->spec && in.reuse->mesh_path == in.mesh_path &&
                    (!in.reuse->cad || in.reuse->cad_grid == in.cad_grid) &&
                    in.reuse->mesh_units == in.mesh_units))) {
    return in.reuse;
  }
  auto s = std::make_shared<LoadedSource>();
  if (in.surface) {
    s->spec = *in.surface;
    s->requested = *in.surface;
    s->surface = make_spec_surface(*in.surface);
    const auto [nu, nv] = spec_grid(*in.surface, *s->surface);
    s->spec->nu = nu;
    s->spec->nv = nv;
    if (!in.surface->formula.empty()) {
      require_regular_samples(*s->surface, nu, nv);
      s->note = static_cast<const FormulaSurface&>(*s->surface).orientation_note();
    }
    s->grid = sample_grid(*s->surface, nu, nv);
    s->grid_mesh = grid_to_mesh(*s->grid);
    s->catmull = assembled_mesh(flatten_catmull(*s->grid));
    s->catmull_label = "Catmull";
    s->description = s->surface->name() + " " + std::to_string(nu) + " x " + std::to_string(nv);
  } else if (is_cad_file_name(in.mesh_path)) {
    s->mesh_path = in.mesh_path;
#ifdef UNFURL_HAVE_CAD
    s->cad = std::make_shared<const CadModel>(read_cad_model(in.mesh_path));
    s->catmull = assembled_mesh(
        flatten_cad(*s->cad, "catmull", {}, {.grid = in.cad_grid, .faces = {}, .join = {}}).result);
    s->cad_grid = in.cad_grid;
    s->catmull_label = "Catmull per face";
    s->description = in.mesh_path + ": " + std::to_string(s->cad->faces.size()) + " face(s), " +
                     std::to_string(s->cad->edges.size()) + " edge(s) shared, " + std::to_string(in.cad_grid.first) +
                     " x " + std::to_string(in.cad_grid.second) + " per face";
#else
    throw InvalidInput(error_message(in.mesh_path, "this build of the viewer reads no CAD files (Open CASCADE was "
                                                   "not found when it was built)"));
#endif
  } else {
    if (in.mesh_path.empty()) throw InvalidInput(error_message("viewer", "no surface and no mesh file given"));
    s->mesh_path = in.mesh_path;
    s->mesh_units = in.mesh_units;
    MeshFileContent content = read_mesh_file(in.mesh_path, {.gltf = {}, .units = in.mesh_units});
    s->mesh = std::move(content.mesh);
    for (const std::string& n : content.notes) s->note += (s->note.empty() ? "" : "\n") + in.mesh_path + ": " + n;
    s->catmull = *s->mesh;
    set_planar_projection_uv(s->catmull);
    s->catmull_label = "projection";
    s->description =
        in.mesh_path + (in.mesh_units == LengthUnit::mm ? "" : " (read in " + length_unit_name(in.mesh_units) + ")");
  }
  return s;
}

FlattenOutput run_flatten_job(const FlattenInput& in, Progress* progress) {
  FlattenOutput out;
  out.list = in.pieces;
  out.method = in.method;
  const MethodInfo& method = find_method(in.method);
  // Refused before sampling or flattening when it cannot fit, as `unfurl flatten` refuses it.
  if (in.surface && !(in.reuse && in.reuse->requested == in.surface)) {
    const auto [nu, nv] = spec_grid(*in.surface, *make_spec_surface(*in.surface));
    cli::require_memory(
        estimate_flatten_bytes(static_cast<long long>(nu) * nv, method),
        in.surface->name + " on a " + std::to_string(nu) + "x" + std::to_string(nv) + " grid with " + in.method);
  }
  out.source = load_source(in);
  const LoadedSource& src = *out.source;
  if (src.mesh)
    cli::require_memory(estimate_flatten_bytes(src.mesh->num_vertices(), method), src.mesh_path + ": " + in.method);
  const auto t0 = std::chrono::steady_clock::now();
  out.cuts = in.cuts;
  out.cuts_name = in.cuts_name;
  if (in.cuts && !src.curve_mesh())
    throw InvalidInput(error_message(in.cuts_name, "curves are cut along on mesh files and sampled surfaces, not on the CAD file " +
                                                       src.mesh_path + " (its faces share no vertices)"));
  if (in.cuts && !method.on_mesh)  // the pieces of a cut surface are meshes
    throw InvalidInput(error_message(in.cuts_name, "the pieces of a cut are meshes, and " + in.method + " " + method.mesh_refusal));
  if (in.cuts) {
    if (!in.pieces.specs.empty())
      throw InvalidInput(error_message(in.cuts_name, "picked pieces are on the uncut mesh: remove them or uncut"));
    auto cut = std::make_shared<const CutResult>(cut_along_curves(*src.curve_mesh(), *in.cuts, in.cuts_name));
    FlattenOptions opts = in.options;
    PieceList automatic = in.pieces;
    automatic.auto_cover = true;  // the pieces of the cut are covered by the automatic rule
    if (method.pieces) opts.pieces = pieces_options(automatic, progress);
    opts.arap.progress = progress;
    opts.lae.progress = progress;
    out.flat = flatten_cut(*cut, in.method, opts);
    out.seams = cut_seams(*cut, out.flat);
    out.cut = std::move(cut);
  } else if (src.cad) {
#ifdef UNFURL_HAVE_CAD
    FlattenOptions opts = in.options;
    if (method.pieces) opts.pieces = pieces_options(in.pieces, progress);
    opts.relax.progress = progress;
    opts.arap.progress = progress;
    opts.lae.progress = progress;
    CadFlattenOptions co{.grid = in.cad_grid, .faces = {}, .join = in.join_faces.groups};
    if (in.join_faces.all) co.join = connected_face_groups(*src.cad);
    out.flat = flatten_cad(*src.cad, in.method, opts, co).result;
#endif
  } else if (!src.grid) {
    try {
      FlattenOptions opts = in.options;
      // The piece methods grow the picked mesh curves first (flatten_mesh_pieces), as on a grid.
      if (method.pieces) opts.pieces = pieces_options(in.pieces, progress);
      opts.arap.progress = progress;  // the bar follows ARAP's iterations
      opts.lae.progress = progress;
      out.flat = flatten_mesh(*src.mesh, in.method, opts);
    } catch (const InvalidInput& e) {
      // A picked curve the mesh refuses is the pick's error, not a reason to show a projection.
      if (method.pieces && !in.pieces.specs.empty() && method.meshes) throw;
      // Shown, not fatal: the mesh is displayed with its projection on both sides.
      out.warning = e.what();
      out.flat = single_chart_flattening("projection", src.catmull, false);
    }
  } else {
    FlattenOptions opts = in.options;
    opts.pieces = pieces_options(in.pieces, progress);
    opts.relax.progress = progress;
    opts.arap.progress = progress;
    opts.lae.progress = progress;
    out.flat = flatten_grid(*src.grid, in.method, opts);
  }
  measure_charts(out.flat);  // the pieces panel shows each piece's indices
  if (out.warning.empty() && !out.flat.charts.empty()) out.problems = check_flattening(out.flat);
  out.ms = ms_since(t0);
  if (progress) progress->fraction = 1.0;
  return out;
}

std::vector<std::string> problem_lines(const FlattenOutput& out) {
  std::vector<std::string> lines;
  if (out.problems.empty()) return lines;
  lines.push_back(std::to_string(out.problems.size()) + " problem(s) in this result:");
  for (const Problem& p : out.problems) lines.push_back("  " + p.text());
  return lines;
}

}  // namespace unfurl::viewer
