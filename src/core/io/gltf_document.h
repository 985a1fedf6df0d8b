#pragma once
/// The start and the end of a glTF 2.0 document that unfurl writes through tinygltf: the Model's
/// asset and buffer 0 before anything is appended (gltf_buffer.h), and its serialisation in memory.
/// tinygltf 2.7's WriteGltfSceneToFile reports success for a .glb it could not open and checks no
/// write error, and its GLB writer stores 32-bit lengths without an overflow check (see gltf.h): the
/// bytes are made here and written by the caller (write_file_bytes). Shared by the writers
/// gltf_write.cpp and gltf_flattening.cpp.
#include <tiny_gltf.h>

#include <string>

namespace unfurl::detail {

/// An empty Model: asset version "2.0", generator "unfurl", one empty buffer (buffer 0).
tinygltf::Model new_gltf_model();

/// The bytes of `model` with buffer 0 padded to a multiple of 4 bytes: binary GLB when `binary`,
/// else pretty-printed JSON with the buffers (and images in bufferViews) in base64 data URIs. Throws
/// IoError "<name>: tinygltf could not serialise the glTF document", and InvalidInput "<name>: <what>
/// too large for a glTF binary (4 GiB)" for a GLB of 2^32 bytes or more.
std::string gltf_document_bytes(tinygltf::Model& model, bool binary, const std::string& name, const std::string& what);

}  // namespace unfurl::detail
