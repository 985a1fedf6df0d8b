#include <iostream>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/input_source.h"
#include "core/cad/face_grid.h"
#include "core/io/mesh_file.h"
#include "core/mesh/validate.h"
#include "core/surface/formula/formula_surface.h"

namespace unfurl::cli {

const char* const kInfoHelp =
    "usage: unfurl info <mesh-file | surface | CAD file> [--units U] [--grid NUxNV] [--param k=v]\n"
    "                   [--domain D]\n"
    "\n"
    "Reads an OBJ, OFF, glTF, GLB, STL or PLY mesh and prints its validation report: counts, index and\n"
    "coordinate errors, degenerate triangles, non-manifold edges and vertices, boundary loops,\n"
    "connected components, Euler characteristic and genus, and the size of its bounding box in mm.\n"
    "A built-in or formula surface (or a .surface file) prints its domain, seams, parameters and\n"
    "size; a CAD file (.step, .stp, .iges, .igs) each face's surface type, (u,v) domain, trim (the\n"
    "share of its grid's quads inside it) and size, and the edges shared by two faces.\n"
    "Exit code 1 if the file cannot be read.\n"
    "\n";

namespace {

void print_size(std::ostream& out, const MatrixX3d& V, const std::string& unit_note) {
  if (V.rows() == 0 || !V.allFinite()) return;
  const Eigen::RowVector3d size = V.colwise().maxCoeff() - V.colwise().minCoeff();
  out << "size: " << size(0) << " x " << size(1) << " x " << size(2) << " mm" << unit_note << "\n";
}

void print_domain(std::ostream& out, const ParamDomain& d) {
  out << "u in [" << d.u0 << ", " << d.u1 << "]" << (d.periodic_u ? " (closed)" : "") << ", v in [" << d.v0 << ", "
      << d.v1 << "]" << (d.periodic_v ? " (closed)" : "");
}

void print_surface(const InputSource& in) {
  std::cout << in.label << ": parametric surface, ";
  print_domain(std::cout, in.grid->domain);
  std::cout << ", sampled " << in.grid->nu << "x" << in.grid->nv << "\n";
  if (const auto* f = dynamic_cast<const FormulaSurface*>(in.surface.get()))
    for (const FormulaParam& p : f->params())
      std::cout << "  parameter " << p.name << " = " << p.value << " (default " << p.default_value << ")\n";
  if (!in.note.empty()) std::cout << "  " << in.note << "\n";
  std::cout << "  ";
  print_size(std::cout, in.grid->M, "");
}

void print_cad(const InputSource& in) {
#ifdef UNFURL_HAVE_CAD
  const CadModel& m = *in.cad;
  std::cout << m.path << ": CAD model, " << m.faces.size() << " face(s), " << m.edges.size()
            << " edge(s) shared by two faces (seams)\n";
  for (const CadFace& f : m.faces) {
    std::cout << "  face " << f.index << ": " << f.kind << (f.reversed ? " (reversed: u mirrored)" : "") << ", ";
    print_domain(std::cout, f.surface->domain());
    const FaceGrid fg = sample_face(f, in.cad_grid.first, in.cad_grid.second);
    const int quads = (fg.grid.nu - 1) * (fg.grid.nv - 1);
    std::cout << ", " << (fg.trimmed() ? "trimmed: " : "untrimmed: ") << quads - fg.outside_quads << " of " << quads
              << " quads of its " << fg.grid.nu << "x" << fg.grid.nv << " grid inside (" << fg.crossed_quads
              << " of them crossed by the trim), ";
    print_size(std::cout, fg.grid.M, "");
  }
  for (const CadEdge& e : m.edges) {
    std::cout << "  seam edge " << e.index << ": faces";
    for (int k : e.faces) std::cout << " " << k;
    std::cout << ", " << e.length_mm << " mm\n";
  }
#else
  (void)in;  // load_input refuses CAD files in a build without Open CASCADE
#endif
}

}  // namespace

int cmd_info(const Args& args) {
  const ParsedArgs a = parse_args(args, {{"--units", "--surface", "--grid", "--domain"}, {"--param"}, {}}, "info");
  if (a.help) {
    std::cout << kInfoHelp << kUnitsHelp << kSurfaceHelp;
    return 0;
  }
  const std::string what = surface_argument(a, "info");
  if (source_kind(what) != SourceKind::mesh_file) {
    std::optional<std::pair<int, int>> grid;
    if (auto g = a.value("--grid")) grid = parse_grid(*g);
    const InputSource in = load_input(what, grid, parse_params(a.list("--param")), units_flag(a), a.value("--domain"));
    if (in.cad) {
      print_cad(in);
    } else {
      print_surface(in);
    }
    return 0;
  }
  if (a.value("--grid") || !a.list("--param").empty())
    throw UsageError("--grid and --param apply to surfaces, not to the mesh file " + what);
  const LengthUnit units = units_flag(a).value_or(default_length_unit(what));
  const TriMesh m = read_mesh_warning(what, units);
  const ValidationReport r = validate(m);
  std::cout << format_report(r, what);
  if (r.non_finite_vertices.empty() && m.num_vertices() > 0)
    print_size(std::cout << "  ", m.V, " (coordinates read in " + length_unit_name(units) + ")");
  return 0;
}

}  // namespace unfurl::cli
