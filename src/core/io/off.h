#pragma once
/// Object File Format (OFF) reading and writing, as used by Geomview and CGAL's data sets.
#include <string>
#include <string_view>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// Reads an ASCII OFF file: a header keyword OFF, optionally prefixed by ST, C and/or N (STOFF, COFF,
/// NOFF, CNOFF, ...), then `#V #F [#E]` (on the header line or the next one; #E is ignored), #V vertex
/// lines `x y z [extra columns]` and #F face lines `n i0 .. i(n-1) [colour]`; extra columns are
/// ignored. The format is read line by line; `#` starts a comment anywhere, blank lines are skipped,
/// LF / CRLF / CR line ends are accepted. Polygons are fanned from their first corner into n-2
/// triangles (i0,i1,i2), (i0,i2,i3), ... OFF carries no texture coordinates: UV and FUV stay empty.
/// The header counts are checked against the content: fewer lines is "truncated", more non-comment
/// lines after the last face is an error.
/// Throws IoError "<path>: ..." for a missing, empty, truncated or malformed file (no OFF header,
/// unsupported 4OFF / nOFF / binary variants, bad number, face with fewer than 3 corners), and
/// InvalidInput "<path>: line L: ..." for an index out of range or "<path>: vertex i has a non-finite
/// coordinate (NaN)".
TriMesh read_off(const std::string& path);

/// Parses the bytes of an OFF file held in memory exactly as read_off parses a file's content; name
/// stands for the file in every message. Throws as read_off does.
TriMesh read_off_bytes(std::string_view bytes, const std::string& name);

/// Writes mesh as OFF (`OFF`, `#V #F 0`, vertices, `3 a b c` faces) with the shortest decimal form that
/// reads back to the same double; UVs are not stored. Throws InvalidInput for an index out of range or a
/// non-finite coordinate (require_writable), IoError when the file cannot be written.
void write_off(const std::string& path, const TriMesh& mesh);

/// The bytes write_off writes, in memory; `name` (the file or "-") appears in the errors.
std::string off_text(const TriMesh& mesh, const std::string& name);

}  // namespace unfurl
