#pragma once
/// STL (stereolithography) reading, ASCII and binary (3D Systems 1989).
#include <string>
#include <string_view>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// Reads an STL file, ASCII or binary. The form is told by size, not by the first word (binary files
/// may begin with "solid" too): a file of at least 84 bytes whose size is exactly 84 + 50 x N, N the
/// little-endian uint32 at byte 80, is binary (80-byte header, then per facet 12 float32 — normal,
/// three corners — and a 2-byte attribute); otherwise a file beginning with "solid" is ASCII
/// (`solid [name]`, facets `facet normal nx ny nz` / `outer loop` / `vertex x y z` ... / `endloop` /
/// `endfacet`, `endsolid [name]`; keywords in any case, several solids in one file allowed, a loop of
/// more than 3 vertices fanned from its first as read_obj does); anything else is refused. Normals and
/// attributes are ignored.
/// STL stores no shared vertices: corners with exactly equal positions (as doubles, so -0 equals +0)
/// become one vertex, numbered by first occurrence. A facet two of whose corners are equal thus becomes
/// a face with a repeated index, kept as the other readers keep degenerate faces (validate reports it).
/// STL has no texture coordinates: UV and FUV stay empty.
/// Throws IoError "<path>: ..." for a missing, empty, truncated or malformed file (size not matching
/// the binary facet count, unexpected keyword in ASCII, no facets), and InvalidInput "<path>: facet K
/// has a non-finite coordinate (NaN)".
TriMesh read_stl(const std::string& path);

/// Parses the bytes of an STL file held in memory exactly as read_stl parses a file's content; name
/// stands for the file in every message. Throws as read_stl does.
TriMesh read_stl_bytes(std::string_view bytes, const std::string& name);

}  // namespace unfurl
