#pragma once
/// The curves file: surface curves (curves/surface_curve.h) as JSON, read and written by the command
/// line and the viewer. One object:
///
///   { "format": "unfurl-curves", "version": 1, "vertex_count": 8412,
///     "curves": [ { "name": "heel seam", "closed": false,
///                   "points": [ {"vertex": 12}, {"edge": [12, 40], "t": 0.25},
///                               {"face": 7, "bary": [0.2, 0.3, 0.5]} ] } ] }
///
/// `vertex_count` is the vertex count of the mesh the curves were drawn on (checked when the curves are
/// used: indices mean nothing on another mesh). A point is at a vertex, on the edge between two vertices
/// at parameter t from the first (0..1), or inside a face at barycentric coordinates of its corners.
/// "name" (default "") and "closed" (default false) are optional; unknown keys are refused, so a typo
/// is not silently ignored. Indices are 0-based.
#include <string>
#include <string_view>

#include "core/curves/surface_curve.h"

namespace unfurl {

/// Parses the text of a curves file; `name` (the file) appears in every message. Throws IoError
/// "<name>: not JSON: ..." for malformed JSON, InvalidInput "<name>: curve K point I: ..." for a
/// missing or mistyped field, an unknown key, a non-integer or negative index, or a non-finite number.
/// Does not check the curves against a mesh (check_surface_curves does).
SurfaceCurveSet parse_surface_curves(std::string_view text, const std::string& name);

/// Reads a curves file (see above). Throws IoError naming the file when it cannot be read, and as
/// parse_surface_curves does.
SurfaceCurveSet read_surface_curves(const std::string& path);

/// The JSON text of `set` (numbers in the shortest form that reads back to the same double).
std::string surface_curves_text(const SurfaceCurveSet& set);

/// Writes `set` to a curves file. Throws IoError naming the file when it cannot be written.
void write_surface_curves(const std::string& path, const SurfaceCurveSet& set);

}  // namespace unfurl
