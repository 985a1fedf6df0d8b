#pragma once
/// Appending binary data to a tinygltf Model being written: buffer 0 grows by 4-byte aligned
/// bufferViews (Khronos glTF 2.0 specification, section 3.6.2.4 "Data Alignment"), each with its
/// accessor (triangle indices and positions with their bounds among them). Shared by the writers
/// gltf_write.cpp and gltf_flattening.cpp.
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string_view>
#include <vector>

namespace unfurl::detail {

/// Appends `bytes` to buffer 0 of `model` (created when missing) as a new bufferView, 4-byte
/// aligned, with `target` (0: none, as for images); returns the view's index.
inline int add_buffer_view(tinygltf::Model& model, std::string_view bytes, int target) {
  if (model.buffers.empty()) model.buffers.resize(1);
  std::vector<unsigned char>& bin = model.buffers[0].data;
  bin.resize((bin.size() + 3) / 4 * 4, 0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = bin.size();
  view.byteLength = bytes.size();
  view.target = target;
  bin.insert(bin.end(), bytes.begin(), bytes.end());
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size()) - 1;
}

/// Appends `values` as a new bufferView and adds an accessor of `component_type` and `type` (SCALAR,
/// VEC2 or VEC3) over it; returns the accessor's index.
template <class T>
int add_accessor(tinygltf::Model& model, const std::vector<T>& values, int component_type, int type, int target) {
  tinygltf::Accessor acc;
  acc.bufferView = add_buffer_view(
      model, {reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T)}, target);
  acc.componentType = component_type;
  acc.type = type;
  const int per = type == TINYGLTF_TYPE_VEC3 ? 3 : type == TINYGLTF_TYPE_VEC2 ? 2 : 1;
  acc.count = values.size() / static_cast<std::size_t>(per);
  model.accessors.push_back(acc);
  return static_cast<int>(model.accessors.size()) - 1;
}

/// Appends the triangle indices `indices` of a primitive with `vertex_count` vertices as an index
/// accessor: UNSIGNED_SHORT while every index stays below the u16 primitive-restart value 65535
/// (vertex_count <= 65535), else UNSIGNED_INT; returns the accessor's index.
inline int add_indices(tinygltf::Model& model, const std::vector<std::uint32_t>& indices, std::size_t vertex_count) {
  if (vertex_count <= 65535) {
    const std::vector<std::uint16_t> small(indices.begin(), indices.end());
    return add_accessor(model, small, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR,
                        TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  }
  return add_accessor(model, indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                      TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
}

/// Appends the float VEC3 positions `P` (x, y, z per vertex) as a POSITION accessor with the min
/// and max of each coordinate, which the specification requires of POSITION (section 3.7.2.1);
/// returns the accessor's index.
inline int add_positions(tinygltf::Model& model, const std::vector<float>& P) {
  const int acc =
      add_accessor(model, P, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER);
  std::vector<double> lo(3, INFINITY), hi(3, -INFINITY);
  for (std::size_t i = 0; i < P.size(); ++i) {
    lo[i % 3] = std::min(lo[i % 3], static_cast<double>(P[i]));
    hi[i % 3] = std::max(hi[i % 3], static_cast<double>(P[i]));
  }
  model.accessors[static_cast<std::size_t>(acc)].minValues = lo;
  model.accessors[static_cast<std::size_t>(acc)].maxValues = hi;
  return acc;
}

}  // namespace unfurl::detail
