#include "cli/input_source.h"

#include <filesystem>
#include <iostream>
#include <utility>

#include "cli/cli_args.h"
#include "cli/parse/did_you_mean.h"
#include "core/cad/cad_file_name.h"
#ifdef UNFURL_HAVE_CAD
#include "core/cad/read_cad_model.h"
#endif
#include "core/io/mesh_file.h"
#include "core/mesh/validate.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/formula/formula_parser.h"
#include "core/surface/formula/formula_surface.h"
#include "core/surface/regular_samples.h"

namespace unfurl::cli {

const char* const kUnitsHelp =
    "  --units U         unit of the mesh file's coordinates: mm (default: the numbers are\n"
    "                    millimetres, as before; glTF's default is m, its specification's unit), cm,\n"
    "                    m or in; they are multiplied by 1, 10, 1000 or 25.4 on reading, since flat\n"
    "                    coordinates, scale bars and reports are in mm\n";

const char* const kSurfaceHelp =
    "  --surface S       the surface instead of the positional argument: a built-in name, formulas\n"
    "                    'x=F; y=F; z=F' in u and v (with + - * / ^, sin cos tan asin acos atan\n"
    "                    atan2 sinh cosh tanh exp log sqrt abs, pi, e; NAME=F statements are\n"
    "                    parameters, set by --param), or a .surface file (docs/gallery/README.md)\n"
    "  --domain D        a formula's domain U0:U1,V0:V1 (constant formulas, e.g. 0:2*pi,-1:1)\n"
    "  --surface F.step  a CAD file (.step, .stp, .iges, .igs): every face, flattened face by face on\n"
    "                    its own (u,v) domain (--grid per face, default 65x65), trimmed faces over\n"
    "                    the quads clipped to their trim; --face K flattens face K only\n";

SourceKind source_kind(const std::string& what) {
  if (is_builtin_surface(what)) return SourceKind::builtin;
  if (is_surface_formula_text(what)) return SourceKind::formula;
  if (is_surface_file_name(what)) return SourceKind::surface_file;
  if (is_cad_file_name(what)) return SourceKind::cad_file;
  return SourceKind::mesh_file;
}

std::string surface_argument(const ParsedArgs& a, const std::string& command) {
  const auto flag = a.value("--surface");
  if (flag && !a.positional.empty())
    throw UsageError(command + ": give the surface once, as --surface or as the argument '" + a.positional[0] + "'");
  if (flag) return *flag;
  if (a.positional.size() != 1) throw UsageError(command + ": expected one surface name, formula or mesh file");
  return a.positional[0];
}

std::optional<LengthUnit> units_flag(const ParsedArgs& a) {
  if (auto u = a.value("--units")) return parse_length_unit(*u);
  return std::nullopt;
}

InputSource load_input(const std::string& what, const std::optional<std::pair<int, int>>& grid,
                       const std::map<std::string, double>& params, const std::optional<LengthUnit>& units,
                       const std::optional<std::string>& domain, const std::function<void(int, int)>& before_sampling) {
  InputSource in;
  in.label = what;
  const SourceKind kind = source_kind(what);
  if (domain && kind != SourceKind::formula && kind != SourceKind::surface_file)
    throw UsageError("--domain applies to formula surfaces only, not to " + what);
  if (kind == SourceKind::cad_file) {
    if (units) throw UsageError("--units applies to mesh files only: the CAD file " + what + " carries its unit (read in mm)");
    if (!params.empty()) throw UsageError("--param applies to built-in and formula surfaces only, not to the CAD file " + what);
#ifdef UNFURL_HAVE_CAD
    in.cad = std::make_shared<const CadModel>(read_cad_model(what));
    if (grid) in.cad_grid = *grid;
    if (before_sampling) before_sampling(in.cad_grid.first, in.cad_grid.second);  // one face at a time
    return in;
#else
    throw UsageError(what + ": this build of unfurl reads no CAD files (Open CASCADE was not found when it was built)");
#endif
  }
  if (kind != SourceKind::mesh_file) {
    if (units)
      throw UsageError("--units applies to mesh files only: the " +
                       std::string(kind == SourceKind::builtin ? "built-in" : "formula") + " surface " + what +
                       " is in millimetres");
    std::pair<int, int> size;
    if (kind == SourceKind::builtin) {
      in.surface = make_builtin_surface(what, params);
      size = grid ? *grid : builtin_default_grid(what);
    } else {
      std::shared_ptr<const FormulaSurface> f;
      try {
        f = make_formula_surface(kind == SourceKind::formula ? parse_surface_formula(what, "--surface")
                                                             : read_surface_file(what),
                                 params, domain);
      } catch (const FormulaError& e) {  // typed on the command line: a usage error, as a bad flag value
        if (kind == SourceKind::formula || e.where == "--domain") throw UsageError(e.what());
        throw;  // a fault in a file: an input error naming the file and line
      } catch (const InvalidInput& e) {
        if (kind == SourceKind::formula) throw UsageError(e.what());
        throw;
      }
      in.label = f->name();
      in.note = f->orientation_note();
      in.surface = f;
      size = grid ? *grid : f->default_grid();
    }
    if (before_sampling) before_sampling(size.first, size.second);
    if (kind != SourceKind::builtin) require_regular_samples(*in.surface, size.first, size.second);
    in.grid = sample_grid(*in.surface, size.first, size.second);
    return in;
  }
  std::error_code ec;
  if (mesh_file_extension(what).empty() && !std::filesystem::exists(what, ec))
    throw UsageError("unknown surface or mesh file '" + what + "'" + did_you_mean(what, builtin_surface_names()) +
                     " (surfaces: see unfurl surfaces; mesh files: .obj, .off, .gltf, .glb, .stl, .ply)");
  if (grid) throw UsageError("--grid applies to built-in surfaces only, not to the mesh file " + what);
  if (!params.empty()) throw UsageError("--param applies to built-in surfaces only, not to the mesh file " + what);
  in.units = units.value_or(default_length_unit(what));
  MeshFileContent content = read_mesh_file(what, {.gltf = {}, .units = in.units});
  in.mesh = std::move(content.mesh);
  in.read_notes = std::move(content.notes);
  require_valid_indices(*in.mesh, what);
  return in;
}

void refuse_curves_on_cad(const InputSource& in, const std::string& flag) {
  if (!in.mesh && !in.grid)
    throw UsageError(flag + ": " + in.label +
                     ": curves are drawn on mesh files and sampled surfaces, not on CAD files");
}

TriMesh curve_mesh(const InputSource& in, const std::string& flag) {
  refuse_curves_on_cad(in, flag);
  return in.mesh ? *in.mesh : grid_to_mesh(*in.grid);
}

TriMesh read_mesh_warning(const std::string& file, LengthUnit units) {
  MeshFileContent content = read_mesh_file(file, {.gltf = {}, .units = units});
  for (const std::string& n : content.notes) std::cerr << "unfurl: warning: " << file << ": " << n << "\n";
  return std::move(content.mesh);
}

}  // namespace unfurl::cli
