#pragma once
/// Wavefront OBJ reading and writing (positions, texture coordinates, faces).
#include <string>
#include <string_view>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// Reads an OBJ file: `v x y z [w ...]` (extra columns such as vertex colours ignored), `vt u [v [w]]`
/// (missing v = 0) and `f` with corners `v`, `v/vt`, `v//vn` or `v/vt/vn`; indices are 1-based, negative
/// ones count back from the last vertex defined so far. A polygon of n corners becomes n-2 triangles
/// fanned from its first corner (v0,v1,v2), (v0,v2,v3), ... Normals, `vp`, `l`, `p`, `o`, `g`, `s`,
/// `usemtl`, `mtllib`, unknown keywords and `#` comments are ignored; LF, CRLF and CR line ends are
/// accepted. Texture coordinates become UV / FUV when faces reference them (then every face must);
/// otherwise UV and FUV stay empty. Coordinates are read exactly (std::from_chars).
/// Throws IoError "<path>: ..." for a missing, empty or malformed file (bad number, face with fewer than
/// 3 corners, corners mixing with and without vt), and InvalidInput "<path>: line L: ..." for an index
/// out of range ("face index 9 out of range (8 vertices)"), index 0, faces that use vt while others do not,
/// or a NaN / infinite coordinate.
TriMesh read_obj(const std::string& path);

/// Parses the bytes of an OBJ file held in memory exactly as read_obj parses a file's content; name
/// stands for the file in every message ("<name>: line L: ..."). Throws as read_obj does.
TriMesh read_obj_bytes(std::string_view bytes, const std::string& name);

/// Writes mesh as OBJ: `v` lines, `vt` lines when it has UVs, and `f a/t b/t c/t` (or `f a b c`), with
/// the shortest decimal form that reads back to the same double. Throws InvalidInput for an index out
/// of range or a non-finite coordinate (require_writable), IoError when the file cannot be written.
void write_obj(const std::string& path, const TriMesh& mesh);

/// The bytes write_obj writes, in memory; `name` (the file or "-") appears in the errors.
std::string obj_text(const TriMesh& mesh, const std::string& name);

}  // namespace unfurl
