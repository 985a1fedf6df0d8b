#pragma once
/// glTF 2.0 reading (.gltf with embedded or external buffers, .glb) and writing, both through tinygltf
/// (gltf_read.cpp, gltf_write.cpp; the GLB container check in glb_container.h).
///
/// What tinygltf 2.7 (Debian's libtinygltf) does not do, and how this module makes up for it:
/// - Its GLB loader accepts a BIN chunk whose length overruns the file by less than the 8-byte chunk
///   header; detail::check_glb_container checks the container first.
/// - It throws std::out_of_range for a GLB whose BIN-chunk buffer declares byteLength 0;
///   detail::check_glb_buffers rejects that buffer first.
/// - Its file callbacks open whatever an external buffer's URI names: a directory made it throw
///   std::bad_alloc, a FIFO would block. read_gltf reads external buffers from regular files only.
/// - TinyGLTF::WriteGltfSceneToFile reports success for a .glb it could not open and checks no write
///   error, and WriteBinaryGltfStream stores 32-bit lengths without an overflow check. write_gltf
///   serialises with WriteGltfSceneToStream in memory, rejects a .glb of 4 GiB or more, and writes the
///   bytes itself, so every write failure is an IoError naming the file.
/// Nothing the writer needs (buffers, views, accessors with min/max, custom attributes, nodes, meshes,
/// and for later materials and per-piece nodes) is beyond tinygltf's Model.
#include <string>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// Tunables of read_gltf.
struct GltfReadOptions {
  /// -1: merge every primitive instance. k >= 0: read only the k-th primitive instance, counted in scene
  /// traversal order (scene nodes depth first, children in order, a mesh's primitives in order).
  int primitive = -1;
  /// For files without the `_UNFURL_VERTEX` attribute: merge glTF vertices whose world positions are
  /// bit-identical, so a mesh split at UV seams or hard normals gets its welded topology back (UV/FUV keep
  /// the split). false: one TriMesh vertex per glTF vertex.
  bool weld_by_position = true;
};

/// Reads the triangle primitives of a glTF 2.0 file (.gltf JSON or .glb binary, told apart by the
/// "glTF" magic; a .glb without it is an error) into one mesh in world coordinates.
/// - Instances: the nodes of the default scene (scene 0 when none is set) with their world transforms
///   (matrix or TRS; faces of mirrored instances, det < 0, are flipped to stay counter-clockwise). If the
///   file has no scene or the scene instantiates no mesh, every mesh is read once with the identity.
/// - Primitives: POSITION (float VEC3); indices of type u8/u16/u32 or none (non-indexed); modes TRIANGLES,
///   TRIANGLE_STRIP and TRIANGLE_FAN (strip/fan triangles with a repeated index, used for stitching, are
///   dropped); points and lines give "non-triangle primitive". byteStride and sparse accessors are
///   honoured; every accessor and bufferView is bounds-checked against its buffer before reading, and
///   an accessor without bufferView (all zeros) may have no more elements than the file and its
///   buffers have bytes.
/// - UVs: TEXCOORD_0 (float, or normalized u8/u16) becomes per-corner UV/FUV with v flipped (v = 1 - v_gltf,
///   glTF's origin is top-left, TriMesh's bottom-left as in OBJ). UVs are kept only if every primitive read
///   has TEXCOORD_0. Vertices are welded as GltfReadOptions::weld_by_position says; UV entries are shared
///   by the glTF vertices with the same welded vertex and the same (u, v).
///   When asset.extras.unfurl_texcoord_0_mm is a number (gltf_flattening.h writes the texture tile
///   there), TEXCOORD_0 counts tiles of that many millimetres: UV = (s, 1 - t) times it.
/// - `_UNFURL_VERTEX` / `_UNFURL_UV` (SCALAR float or unsigned u8/u16, written by write_gltf and
///   gltf_flattening_bytes): the TriMesh vertex and UV index of each glTF vertex, global across the
///   primitives; when every primitive read has `_UNFURL_VERTEX` they rebuild V, F, UV and FUV exactly
///   (no position welding; the first glTF vertex carrying an id gives its position; the distinct ids in
///   increasing order become rows 0, 1, ...).
/// Positions are returned as the file stores them (glTF's unit is the metre: read_mesh converts).
/// Throws IoError "<path>: ..." for a missing, empty or truncated file, bad GLB magic/version/chunks,
/// malformed JSON, a missing or short buffer (.bin absent), or an accessor/bufferView outside its buffer;
/// InvalidInput "<path>: ..." for an index out of range, NaN / infinite values, non-triangle primitives,
/// unsupported accessor types, a node cycle, no triangle primitive, or a bad primitive selection.
TriMesh read_gltf(const std::string& path, const GltfReadOptions& opts = {});

/// Reads a glTF or GLB file held in memory exactly as read_gltf reads a file's content; path names the
/// file in every message, its extension (.glb) and its folder (external buffers are looked up there).
/// Throws as read_gltf does.
TriMesh read_gltf_bytes(const std::string& bytes, const std::string& path, const GltfReadOptions& opts = {});

/// Writes mesh as glTF 2.0 through tinygltf's writer: binary .glb when path ends in .glb (any case),
/// otherwise JSON .gltf with the buffer embedded as a base64 data URI (one self-contained file). One node, one mesh,
/// one TRIANGLES primitive; glTF vertices are the distinct (vertex, UV index) pairs of the corners (plus unreferenced
/// vertices and UVs), with POSITION (float VEC3, with min/max), TEXCOORD_0 (float VEC2, v flipped) when the
/// mesh has UVs, `_UNFURL_VERTEX` and `_UNFURL_UV` (float SCALAR: custom attributes must start with "_"
/// and may not be UNSIGNED_INT; float is exact below 2^24), and u16 or u32 indices. read_gltf rebuilds V,
/// F, UV and FUV exactly up to float32 rounding of the coordinates.
/// Throws InvalidInput for an index out of range, a non-finite coordinate, a mesh without faces, or more
/// than 2^24 vertices or UVs, or a .glb of 4 GiB or more; IoError "<path>: cannot open for writing (...)"
/// or "<path>: write error (...)" when the file cannot be written (see write_file_bytes).
void write_gltf(const std::string& path, const TriMesh& mesh);

/// The bytes write_gltf writes, in memory: GLB when `binary`, else JSON glTF; `name` appears in the errors.
std::string gltf_bytes(const TriMesh& mesh, bool binary, const std::string& name);

}  // namespace unfurl
