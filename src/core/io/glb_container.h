#pragma once
/// The binary glTF (GLB) container: header and chunk layout checks done before tinygltf parses it.
#include <cstddef>
#include <string>
#include <string_view>

namespace unfurl::detail {

/// True when bytes start with the GLB magic "glTF".
bool has_glb_magic(const std::string& bytes);

/// Checks the GLB container of bytes (Khronos glTF 2.0 specification, section 4.4 "Binary glTF Layout"):
/// 12-byte header with version 2 and a length no larger than the file, a non-empty JSON chunk first, then
/// optionally a BIN chunk whose length is a positive multiple of 4 and lies inside the length. The magic
/// is not checked (see has_glb_magic); bytes after the header's length are ignored.
/// Returns the header's length: the bytes to hand to tinygltf.
/// Throws IoError "<path>: truncated glTF binary (...)", "<path>: unsupported glTF binary version N
/// (expected 2)", "<path>: first chunk of the glTF binary is not JSON", "... second chunk ... is not BIN"
/// or "<path>: malformed glTF binary (BIN chunk length ...)".
std::size_t check_glb_container(const std::string& path, const std::string& bytes);

/// Checks the buffers of a GLB's JSON chunk for what tinygltf 2.7 cannot take: a buffer without `uri`
/// (the BIN chunk) whose byteLength is 0 makes it throw std::out_of_range. Call after
/// check_glb_container; JSON that does not parse is left to tinygltf to report.
/// Throws IoError "<path>: buffer I has byteLength 0 (the BIN chunk buffer must not be empty)".
void check_glb_buffers(const std::string& path, const std::string& bytes);

}  // namespace unfurl::detail
