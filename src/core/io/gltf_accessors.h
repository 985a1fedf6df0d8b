#pragma once
/// Decoding of glTF 2.0 accessors (Khronos glTF 2.0 specification, section 3.6 "Binary Data Storage"):
/// component types and sizes, normalised integers, strided buffer views and sparse substitution,
/// every byte range checked against its bufferView and buffer before it is read. Used by gltf_read.cpp.
#include <tiny_gltf.h>

#include <cstddef>
#include <string>
#include <vector>

namespace unfurl::detail {

inline constexpr int kGltfFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;
inline constexpr int kGltfU8 = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
inline constexpr int kGltfU16 = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
inline constexpr int kGltfU32 = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
inline constexpr int kGltfI8 = TINYGLTF_COMPONENT_TYPE_BYTE;
inline constexpr int kGltfI16 = TINYGLTF_COMPONENT_TYPE_SHORT;

/// Bytes of one component of glTF component type `type` (1, 2 or 4); 0 for an unknown type.
int component_size(int type);
/// The specification's name of component type `type` ("FLOAT", "UNSIGNED_SHORT", ...).
const char* component_name(int type);
/// Components of accessor type `type` (SCALAR 1 ... MAT4 16); 0 for an unknown type.
int component_count(int type);
/// The specification's name of accessor type `type` ("SCALAR", "VEC3", ...).
const char* type_name(int type);
/// One component at `p` as a double; `normalized` maps integers to [0, 1] or [-1, 1] (section 3.11).
double decode_component(const unsigned char* p, int type, bool normalized);

/// An accessor's elements: count x components doubles, row by row.
struct AccessorValues {
  std::vector<double> values;
  std::size_t count = 0;
  int components = 0;
};

/// Reads accessor `index` of `model` (`what` names it in messages, `path` the file) as doubles: its
/// bufferView's elements (zeros without one), then its sparse substitutions. `data_bytes` (the file's
/// and its buffers' bytes) bounds an accessor without a bufferView, so that a few bytes cannot ask for
/// gigabytes. Throws IoError "<path>: ..." for a missing accessor, bufferView or buffer or a truncated
/// buffer, InvalidInput for an unknown component type or accessor type, a bad stride, too many
/// elements or a sparse index out of range.
AccessorValues read_accessor(const tinygltf::Model& model, int index, const std::string& what, const std::string& path,
                             std::size_t data_bytes);

}  // namespace unfurl::detail
