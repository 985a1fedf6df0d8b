#pragma once
/// What `unfurl flatten` and friends operate on: a built-in surface (sampled on a grid) or a mesh file.
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/cad/cad_model.h"
#include "core/io/length_unit.h"
#include "core/mesh/tri_mesh.h"
#include "core/surface/sampled_grid.h"
#include "cli/cli_args.h"

namespace unfurl::cli {

struct InputSource {
  std::string label;                  ///< surface name (a formula's `name`, "formula") or file path
  std::optional<SampledGrid> grid;    ///< set for built-in and formula surfaces
  SurfacePtr surface;                 ///< the built-in or formula surface (null for mesh files)
  std::optional<TriMesh> mesh;        ///< set for mesh files, in millimetres
  LengthUnit units = LengthUnit::mm;  ///< the unit the file's coordinates were read in (surfaces: mm)
  std::string note;                   ///< a remark on the surface (non-orientable: how it is cut), or ""
  std::shared_ptr<const CadModel> cad;  ///< set for CAD files (STEP, IGES): flattened face by face
  std::pair<int, int> cad_grid{65, 65};  ///< CAD files: the grid of every face (--grid)
  /// A mesh file's reader notes (MeshFileContent: what it read past, e.g. a PLY header line with an
  /// unknown keyword), without the file's name; flatten prints each as a warning and keeps it in the
  /// result's notes.
  std::vector<std::string> read_notes;
};

/// Where a surface comes from: a built-in name, formulas ('x=..;y=..;z=..', with '='), a .surface
/// file, a CAD file (.step, .stp, .iges, .igs), else a mesh file.
enum class SourceKind { builtin, formula, surface_file, cad_file, mesh_file };
SourceKind source_kind(const std::string& what);

/// The surface argument of a command: --surface S or the one positional, not both (UsageError
/// naming `command`); --domain needs a formula.
std::string surface_argument(const ParsedArgs& a, const std::string& command);

/// A built-in name or a formula surface (inline or a .surface file, over `domain` when given) is
/// sampled on `grid` (or its default grid) with `params`, `before_sampling(nu, nv)` called first
/// (the memory check); a formula surface is refused where it is singular on that grid
/// (require_regular_samples). Anything else is read as a mesh file (OBJ, OFF, glTF, STL, PLY) whose
/// coordinates are in `units` (default mm; scaled to millimetres on reading) and checked for
/// out-of-range indices and non-finite coordinates. --grid / --param given with a mesh file, --units
/// given with a surface (which is in millimetres), --domain with anything but a formula, and a fault
/// in an inline formula (with its column) are a UsageError; a fault in a .surface file is InvalidInput.
/// A CAD file is read whole (read_cad_model: its faces, sampled later face by face on `grid`, default
/// 65 x 65); --param and --units with it are a UsageError (its coordinates are read in mm), and so is
/// any CAD file when this build has no Open CASCADE.
InputSource load_input(const std::string& what, const std::optional<std::pair<int, int>>& grid,
                       const std::map<std::string, double>& params, const std::optional<LengthUnit>& units = {},
                       const std::optional<std::string>& domain = {},
                       const std::function<void(int, int)>& before_sampling = {});

/// Refuses curves on a CAD file (its faces are sampled one by one, with no shared vertices):
/// UsageError "<flag>: <label>: curves are drawn on mesh files and sampled surfaces, not on CAD
/// files" when `in` holds neither a mesh nor a grid; nothing otherwise.
void refuse_curves_on_cad(const InputSource& in, const std::string& flag);

/// The triangle mesh that curves on `in` are drawn on and cut along: a mesh file's mesh, or a
/// sampled surface's grid welded by grid_to_mesh (coincident samples as one vertex, no UVs): vertex
/// for vertex the mesh `unfurl sample --out X.obj` writes on the same grid. A CAD file is refused
/// by refuse_curves_on_cad.
TriMesh curve_mesh(const InputSource& in, const std::string& flag);

/// A mesh file read by a command that shows no result notes (info, analyze, curve): read_mesh_file
/// in `units`, each reader note printed as "unfurl: warning: FILE: NOTE" on stderr.
TriMesh read_mesh_warning(const std::string& file, LengthUnit units);

/// Help lines of --surface and --domain.
extern const char* const kSurfaceHelp;

/// The --units flag of a command reading mesh files: its value parsed (parse_length_unit), or nullopt
/// when absent.
std::optional<LengthUnit> units_flag(const ParsedArgs& a);

/// Help line of --units.
extern const char* const kUnitsHelp;

}  // namespace unfurl::cli
