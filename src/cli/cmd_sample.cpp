#include <iostream>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/gltf_output.h"
#include "cli/input_source.h"
#include "cli/parse/memory_check.h"
#include "cli/parse/output_file.h"
#include "cli/parse/did_you_mean.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/memory_estimate.h"
#include "core/flatten/grid/catmull.h"
#include "core/io/mesh_file.h"
#include "core/surface/builtin_surfaces.h"

namespace unfurl::cli {

const char* const kSampleHelp =
    "usage: unfurl sample <surface> [--grid NUxNV] [--param name=value ...] [--domain D] --out FILE\n"
    "\n"
    "Samples a built-in or formula surface on a regular NU x NV grid along its isoparametrics,\n"
    "splits each quad into two triangles (Bennis section 2.1), welds coincident samples (periodic\n"
    "seams, poles) and writes the mesh; the format follows the extension: .obj, .off, .gltf, .glb.\n"
    "Texture coordinates (OBJ vt, glTF TEXCOORD_1) are the normalised parameters (u, v) in [0,1]; a\n"
    "glTF file is written as `unfurl flatten` writes it (metres, a checker material, TEXCOORD_0 in\n"
    "checker tiles of the parameter square, one node named after the surface).\n"
    "\n"
    "  <surface>         cylinder, cone, hemisphere, sphere, torus, landscape, shoe-last, formulas\n"
    "                    'x=F; y=F; z=F' or a .surface file (or give it as --surface S)\n"
    "  --grid NUxNV      samples along u and v, each 2..20000 (default: per surface)\n"
    "  --param k=v       surface parameter, repeatable; `unfurl surfaces` lists the built-ins'\n"
    "  --domain D        a formula's domain U0:U1,V0:V1\n"
    "  --out FILE        output mesh file (- : OBJ on standard output)\n";

int cmd_sample(const Args& args) {
  const ParsedArgs a = parse_args(args, {{"--grid", "--out", "--surface", "--domain"}, {"--param"}, {}}, "sample");
  if (a.help) {
    std::cout << kSampleHelp;
    return 0;
  }
  const std::string what = surface_argument(a, "sample");
  if (source_kind(what) == SourceKind::mesh_file)
    throw UsageError("sample: unknown surface '" + what + "'" + did_you_mean(what, builtin_surface_names()) +
                     " (see unfurl surfaces; or formulas 'x=..; y=..; z=..', or a .surface file)");
  if (source_kind(what) == SourceKind::cad_file)
    throw UsageError("sample: " + what + " is a CAD file of several faces: `unfurl flatten " + what +
                     " --method catmull` writes them sampled, with (u,v) as texture coordinates");
  const auto out = a.value("--out");
  if (!out) throw UsageError("sample: --out FILE is required");
  OutputSet outputs;
  outputs.declare("--out", *out, OutputKind::mesh);
  const auto params = parse_params(a.list("--param"));
  std::optional<std::pair<int, int>> grid;
  if (auto g = a.value("--grid")) grid = parse_grid(*g);
  int nu = 0, nv = 0;
  const InputSource in = load_input(what, grid, params, {}, a.value("--domain"), [&](int n_u, int n_v) {
    nu = n_u;
    nv = n_v;
    require_memory(estimate_sample_bytes(nu, nv),
                   "sample: " + what + " on a " + std::to_string(nu) + "x" + std::to_string(nv) + " grid");
  });
  if (!in.note.empty()) std::cerr << "unfurl: note: " << in.label << ": " << in.note << "\n";
  const SampledGrid& g = *in.grid;
  const TriMesh m = grid_to_mesh(g, catmull_uv(g, {.physical_scale = false}));
  const std::string ext = mesh_file_extension(*out);
  if (ext == ".gltf" || ext == ".glb") {  // the flatten command's writer: one material and unit rule
    Flattening f = single_chart_flattening("sample", m, false);
    f.charts[0].figures.name = in.label;
    outputs.write(*out, gltf_output_bytes(f, a, *out));
  } else {
    outputs.write(*out, mesh_output_bytes(m, *out));
  }
  outputs.commit();
  message_stream(outputs) << "sampled " << in.label << " on a " << nu << "x" << nv << " grid: " << m.num_vertices()
                          << " vertices, " << m.num_faces() << " triangles -> " << *out << "\n";
  return 0;
}

}  // namespace unfurl::cli
