#include <iostream>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/parse/memory_check.h"
#include "cli/parse/output_file.h"
#include "cli/parse/did_you_mean.h"
#include "core/flatten/memory_estimate.h"
#include "core/flatten/grid/catmull.h"
#include "core/io/mesh_file.h"
#include "core/surface/builtin_surfaces.h"

namespace unfurl::cli {

const char* const kSampleHelp =
    "usage: unfurl sample <surface> [--grid NUxNV] [--param name=value ...] --out FILE\n"
    "\n"
    "Samples a built-in surface on a regular NU x NV grid along its isoparametrics, splits each\n"
    "quad into two triangles (Bennis section 2.1), welds coincident samples (periodic seams,\n"
    "poles) and writes the mesh; the format follows the extension: .obj, .off, .gltf, .glb.\n"
    "Texture coordinates (OBJ vt, glTF TEXCOORD_0) are the normalised parameters (u, v) in [0,1].\n"
    "\n"
    "  <surface>         cylinder, cone, hemisphere, sphere, torus, landscape, shoe-last\n"
    "  --grid NUxNV      samples along u and v, each 2..20000 (default: per surface)\n"
    "  --param k=v       surface parameter, repeatable; `unfurl surfaces` lists them\n"
    "  --out FILE        output mesh file (- : OBJ on standard output)\n";

int cmd_sample(const Args& args) {
  const ParsedArgs a = parse_args(args, {{"--grid", "--out"}, {"--param"}, {}}, "sample");
  if (a.help) {
    std::cout << kSampleHelp;
    return 0;
  }
  if (a.positional.size() != 1) throw UsageError("sample: expected one surface name (see unfurl sample --help)");
  const std::string name = a.positional[0];
  if (!is_builtin_surface(name))
    throw UsageError("sample: unknown surface '" + name + "'" + did_you_mean(name, builtin_surface_names()) +
                     " (see unfurl surfaces)");
  const auto out = a.value("--out");
  if (!out) throw UsageError("sample: --out FILE is required");
  OutputSet outputs;
  outputs.declare("--out", *out, OutputKind::mesh);
  const auto params = parse_params(a.list("--param"));
  const auto [nu, nv] = a.value("--grid") ? parse_grid(*a.value("--grid")) : builtin_default_grid(name);
  require_memory(estimate_sample_bytes(nu, nv),
                 "sample: " + name + " on a " + std::to_string(nu) + "x" + std::to_string(nv) + " grid");
  const SurfacePtr s = make_builtin_surface(name, params);
  const SampledGrid g = sample_grid(*s, nu, nv);
  const TriMesh m = grid_to_mesh(g, catmull_uv(g, {.physical_scale = false}));
  outputs.write(*out, mesh_output_bytes(m, *out));
  outputs.commit();
  message_stream(outputs) << "sampled " << name << " on a " << nu << "x" << nv << " grid: " << m.num_vertices() << " vertices, "
            << m.num_faces() << " triangles -> " << *out << "\n";
  return 0;
}

}  // namespace unfurl::cli
