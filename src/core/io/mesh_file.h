#pragma once
/// Reading meshes by file extension (.obj, .off, .gltf, .glb, .stl, .ply; case-insensitive), writing them
/// (.obj, .off, .gltf, .glb), plus the
/// whole-file helpers the format readers share. Every failure is one line "<path>: <reason>".
#include <optional>
#include <string>
#include <string_view>

#include "core/io/gltf.h"
#include "core/io/length_unit.h"
#include "core/io/mesh_file_content.h"
#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// Tunables of read_mesh, per format.
struct MeshReadOptions {
  GltfReadOptions gltf;  ///< used for .gltf and .glb
  /// The unit of the file's coordinates: V is multiplied by millimetres_per_unit(units) after reading
  /// (every format; texture coordinates are not scaled). nullopt: the format's own unit
  /// (default_length_unit): metres for glTF, whose unit the specification fixes (section 3.4), else
  /// mm, which keeps the numbers as they are.
  std::optional<LengthUnit> units;
};

/// The unit a file's coordinates are read in when none is given: metres for .gltf and .glb (the glTF
/// 2.0 specification's unit), millimetres for every other format (which carry no unit).
LengthUnit default_length_unit(const std::string& path);

/// Reads an OBJ, OFF, glTF, GLB, STL or PLY file, chosen by extension (see read_obj, read_off,
/// read_gltf, read_stl, read_ply_file), with the reader's notes on what it read past (MeshFileContent).
/// Throws IoError for an unknown extension or an unreadable / malformed file, InvalidInput for bad
/// content (indices out of range, non-finite coordinates, non-triangle primitives). V is in millimetres
/// (MeshReadOptions::units).
MeshFileContent read_mesh_file(const std::string& path, const MeshReadOptions& opts = {});

/// read_mesh_file's mesh alone, the reader's notes dropped: for tests and tools that show none (the
/// command line and the viewer read with read_mesh_file and pass the notes on).
TriMesh read_mesh(const std::string& path, const MeshReadOptions& opts = {});

/// Writes mesh as OBJ, OFF, glTF or GLB, chosen by extension (see write_obj, write_off, write_gltf):
/// OBJ and OFF in millimetres (V as it is), glTF and GLB in metres (V / 1000), as read_mesh reads them.
/// Throws IoError for an unknown extension or a file that cannot be written, InvalidInput for a mesh
/// that cannot be stored (see require_writable).
void write_mesh(const std::string& path, const TriMesh& mesh);

/// The bytes write_mesh would write, in memory (glTF in metres, as write_mesh). The format is `format` (".obj", ".off", ".gltf",
/// ".glb") or, when empty, the extension of `name`; `name` (a file, or "-" for standard output)
/// appears in the errors. Throws IoError for an unknown format, InvalidInput as write_mesh.
std::string encode_mesh(const TriMesh& mesh, const std::string& name, const std::string& format = "");

/// Whether `ext` (lower case, with its dot) is a format write_mesh writes: .obj, .off, .gltf, .glb.
bool is_mesh_write_extension(const std::string& ext);

/// The extension of path in lower case with its dot (".obj"), or "" when there is none.
std::string mesh_file_extension(const std::string& path);

/// The whole content of a file. Throws IoError "<path>: cannot open (No such file or directory)",
/// "<path>: is a directory" or "<path>: read error (...)".
std::string read_file_bytes(const std::string& path);

/// Replaces the file at path with bytes. Throws IoError "<path>: cannot open for writing (...)" or
/// "<path>: write error (...)".
void write_file_bytes(const std::string& path, std::string_view bytes);

/// Throws InvalidInput "<path>: ..." unless mesh can be written: every index in range
/// (require_valid_indices) and every coordinate of V and UV finite.
void require_writable(const TriMesh& mesh, const std::string& path);

}  // namespace unfurl
