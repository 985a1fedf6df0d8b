#pragma once
/// PLY (Stanford polygon file format) reading (Turk 1994).
#include <string>
#include <string_view>

#include "core/io/mesh_file_content.h"
#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// Reads a PLY file: `ply`, `format ascii|binary_little_endian|binary_big_endian 1.0`, `comment` and
/// `obj_info` lines, elements `element NAME COUNT` with properties `property TYPE NAME` or
/// `property list COUNT_TYPE ITEM_TYPE NAME` (types char uchar short ushort int uint float double or
/// int8 .. float64), `end_header`, then the elements in header order (ASCII: whitespace-separated
/// values; binary: packed, in the stated byte order). Vertices come from the element `vertex`
/// (properties x, y, z of any numeric type); faces from the list `vertex_indices` (or `vertex_index`)
/// of the element `face` (any count and index types), a polygon of n corners fanned from its first
/// corner into n-2 triangles as read_obj does. Texture coordinates are read when the vertex element
/// has the pair s/t, u/v, texture_u/texture_v or texture_s/texture_t: one UV per vertex, FUV = F.
/// Every other element and property (normals, colours, edges, materials, per-face texcoord lists ...)
/// is read past and ignored. A header line starting with any other word is not a PLY keyword (Turk
/// 1994 knows only those above), but writers put free text there (Blender 2.47: "Created by
/// Blender3D 247 ...") and assimp and most readers skip it: so does read_ply_file, saying so in its
/// notes ("header line 3 skipped: unknown keyword 'Created' (a comment without 'comment'?)", one
/// note for the first such line and a count of the others); a misspelt keyword is skipped alike, and
/// what it leaves out is then refused (no vertex element, a property before any element). The
/// header's counts are checked against the file's size before anything is allocated.
/// Throws IoError "<path>: ..." for a missing, empty, truncated or malformed file (bad header, unknown
/// type, no x/y/z or face list, bad number, face of fewer than 3 corners, content after the last
/// element), and InvalidInput "<path>: ..." for a face index out of range ("face 3 index 9 out of range
/// (8 vertices)") or a non-finite coordinate ("vertex 2 has a non-finite coordinate (NaN)").
MeshFileContent read_ply_file(const std::string& path);

/// read_ply_file's mesh alone, its notes dropped (tests and tools that show no notes).
TriMesh read_ply(const std::string& path);

/// Parses the bytes of a PLY file held in memory exactly as read_ply_file parses a file's content;
/// name stands for the file in every message. Throws as read_ply_file does.
MeshFileContent read_ply_content(std::string_view bytes, const std::string& name);

/// read_ply_content's mesh alone (the fuzz target's entry).
TriMesh read_ply_bytes(std::string_view bytes, const std::string& name);

}  // namespace unfurl
