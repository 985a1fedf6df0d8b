#include "core/io/gltf_document.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/io/gltf_buffer.h"

namespace unfurl::detail {
namespace {

// A document with one 3-byte view (so that buffer 0 needs padding) and one node.
tinygltf::Model three_byte_document() {
  tinygltf::Model model = new_gltf_model();
  (void)add_buffer_view(model, "xyz", 0);
  model.nodes.resize(1);
  model.nodes[0].name = "node";  // tinygltf writes a node without members as null
  model.scenes.resize(1);
  model.scenes[0].nodes = {0};
  model.defaultScene = 0;
  return model;
}

TEST(GltfDocument, ANewModelIsVersion2ByUnfurlWithOneEmptyBuffer) {
  const tinygltf::Model model = new_gltf_model();
  EXPECT_EQ(model.asset.version, "2.0");
  EXPECT_EQ(model.asset.generator, "unfurl");
  ASSERT_EQ(model.buffers.size(), 1u);
  EXPECT_TRUE(model.buffers[0].data.empty());
}

TEST(GltfDocument, TheGlbHeaderCountsItsBytesAndTheBufferIsPaddedToFour) {
  tinygltf::Model model = three_byte_document();
  const std::string glb = gltf_document_bytes(model, true, "x.glb", "mesh");
  ASSERT_GE(glb.size(), 12u);
  EXPECT_EQ(glb.substr(0, 4), "glTF");
  std::uint32_t version = 0, length = 0;
  std::memcpy(&version, glb.data() + 4, 4);
  std::memcpy(&length, glb.data() + 8, 4);
  EXPECT_EQ(version, 2u);
  EXPECT_EQ(length, glb.size());
  EXPECT_EQ(model.buffers[0].data.size(), 4u);
  tinygltf::Model back;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromMemory(&back, &err, &warn, reinterpret_cast<const unsigned char*>(glb.data()),
                                          static_cast<unsigned>(glb.size())))
      << err;
  ASSERT_EQ(back.buffers.size(), 1u);
  EXPECT_EQ(std::string(back.buffers[0].data.begin(), back.buffers[0].data.begin() + 3), "xyz");
  EXPECT_EQ(back.asset.generator, "unfurl");
}

TEST(GltfDocument, TheJsonFormEmbedsTheBufferAsADataUri) {
  tinygltf::Model model = three_byte_document();
  const nlohmann::json j = nlohmann::json::parse(gltf_document_bytes(model, false, "x.gltf", "mesh"));
  EXPECT_EQ(j["asset"]["version"], "2.0");
  EXPECT_EQ(j["buffers"][0]["byteLength"], 4);
  EXPECT_EQ(j["buffers"][0]["uri"].get<std::string>().rfind("data:application/octet-stream;base64,", 0), 0u);
  EXPECT_EQ(j["bufferViews"][0]["byteLength"], 3);
}

}  // namespace
}  // namespace unfurl::detail
