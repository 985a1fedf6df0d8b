#pragma once
/// What `unfurl flatten` and friends operate on: a built-in surface (sampled on a grid) or a mesh file.
#include <map>
#include <optional>
#include <string>

#include "core/io/length_unit.h"
#include "core/mesh/tri_mesh.h"
#include "core/surface/sampled_grid.h"
#include "cli/cli_args.h"

namespace unfurl::cli {

struct InputSource {
  std::string label;                  ///< surface name or file path
  std::optional<SampledGrid> grid;    ///< set for built-in surfaces
  SurfacePtr surface;                 ///< the built-in surface (null for mesh files)
  std::optional<TriMesh> mesh;        ///< set for mesh files, in millimetres
  LengthUnit units = LengthUnit::mm;  ///< the unit the file's coordinates were read in (surfaces: mm)
};

/// A built-in name is sampled on `grid` (or its default grid) with `params`; anything else is read
/// as a mesh file (OBJ, OFF, glTF, STL, PLY) whose coordinates are in `units` (default mm; scaled to
/// millimetres on reading) and checked for out-of-range indices and non-finite coordinates.
/// --grid / --param given with a mesh file, and --units given with a built-in surface (which is in
/// millimetres), are a UsageError.
InputSource load_input(const std::string& what, const std::optional<std::pair<int, int>>& grid,
                       const std::map<std::string, double>& params, const std::optional<LengthUnit>& units = {});

/// The --units flag of a command reading mesh files: its value parsed (parse_length_unit), or nullopt
/// when absent.
std::optional<LengthUnit> units_flag(const ParsedArgs& a);

/// Help line of --units.
extern const char* const kUnitsHelp;

}  // namespace unfurl::cli
