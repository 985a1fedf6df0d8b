#include "core/io/gltf_buffer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <numeric>
#include <vector>

namespace unfurl::detail {
namespace {

// The values accessor `acc` of `model` stores, read back from buffer 0 as T.
template <class T>
std::vector<T> stored(const tinygltf::Model& model, int acc) {
  const tinygltf::BufferView& v =
      model.bufferViews[static_cast<std::size_t>(model.accessors[static_cast<std::size_t>(acc)].bufferView)];
  std::vector<T> out(v.byteLength / sizeof(T));
  std::memcpy(out.data(), model.buffers[0].data.data() + v.byteOffset, v.byteLength);
  return out;
}

TEST(GltfBuffer, IndicesAreU16UpTo65535VerticesAndU32Above) {
  tinygltf::Model model;
  const std::vector<std::uint32_t> I = {0, 65534, 7, 3, 2, 1};
  const int small = add_indices(model, I, 65535);
  const int large = add_indices(model, {0, 65535, 1}, 65536);
  const tinygltf::Accessor& s = model.accessors[static_cast<std::size_t>(small)];
  EXPECT_EQ(s.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  EXPECT_EQ(s.type, TINYGLTF_TYPE_SCALAR);
  EXPECT_EQ(s.count, 6u);
  EXPECT_EQ(stored<std::uint16_t>(model, small), (std::vector<std::uint16_t>{0, 65534, 7, 3, 2, 1}));
  EXPECT_EQ(model.accessors[static_cast<std::size_t>(large)].componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
  EXPECT_EQ(stored<std::uint32_t>(model, large), (std::vector<std::uint32_t>{0, 65535, 1}));
  EXPECT_EQ(model.bufferViews[0].target, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  // 12 bytes of u16, then the u32 view starts on a multiple of 4.
  EXPECT_EQ(model.bufferViews[1].byteOffset, 12u);
}

TEST(GltfBuffer, PositionsCarryTheExactMinAndMaxOfEachCoordinate) {
  tinygltf::Model model;
  (void)add_buffer_view(model, "abc", 0);  // 3 bytes: the positions' view must start at 4
  const std::vector<float> P = {1.5f, -2.0f, 0.25f, -3.0f, 4.0f, 0.25f, 0.0f, 0.0f, -8.5f};
  const int acc = add_positions(model, P);
  const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(acc)];
  EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  EXPECT_EQ(a.type, TINYGLTF_TYPE_VEC3);
  EXPECT_EQ(a.count, 3u);
  EXPECT_EQ(a.minValues, (std::vector<double>{-3.0, -2.0, -8.5}));
  EXPECT_EQ(a.maxValues, (std::vector<double>{1.5, 4.0, 0.25}));
  EXPECT_EQ(model.bufferViews[static_cast<std::size_t>(a.bufferView)].byteOffset, 4u);
  EXPECT_EQ(stored<float>(model, acc), P);
}

}  // namespace
}  // namespace unfurl::detail
