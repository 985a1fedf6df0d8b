#include "core/io/glb_container.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "core/error.h"
#include "core/io/io_test_helpers.h"

namespace unfurl::detail {
namespace {

using test::thrown_message;

void put_u32(std::string& s, std::uint32_t x) { s.append(reinterpret_cast<const char*>(&x), 4); }

/// A GLB of the given chunks (type, payload), with the header's length the sum of its parts.
std::string glb(const std::string& json, const std::string* bin, std::uint32_t version = 2) {
  std::string body;
  put_u32(body, static_cast<std::uint32_t>(json.size()));
  put_u32(body, 0x4E4F534A);
  body += json;
  if (bin != nullptr) {
    put_u32(body, static_cast<std::uint32_t>(bin->size()));
    put_u32(body, 0x004E4942);
    body += *bin;
  }
  std::string out = "glTF";
  put_u32(out, version);
  put_u32(out, static_cast<std::uint32_t>(12 + body.size()));
  return out + body;
}

const std::string kJson = "{\"asset\":{\"version\":\"2.0\"}}     ";  // 32 bytes, space-padded
const std::string kBin(8, '\x07');

std::string error_of(const std::string& bytes) {
  return thrown_message<IoError>([&] { check_glb_container("f.glb", bytes); });
}

void set_u32(std::string& s, std::size_t at, std::uint32_t x) {
  s.replace(at, 4, reinterpret_cast<const char*>(&x), 4);
}

TEST(GlbContainer, MagicIsTheFirstFourBytes) {
  EXPECT_TRUE(has_glb_magic(glb(kJson, &kBin)));
  EXPECT_TRUE(has_glb_magic("glTF"));
  EXPECT_FALSE(has_glb_magic("glT"));
  EXPECT_FALSE(has_glb_magic("{\"asset\":{}}"));
  EXPECT_FALSE(has_glb_magic("GLTF...."));
}

TEST(GlbContainer, ReturnsTheHeaderLengthOfValidContainers) {
  const std::string both = glb(kJson, &kBin);
  EXPECT_EQ(check_glb_container("f.glb", both), 12u + 8u + kJson.size() + 8u + kBin.size());
  const std::string json_only = glb(kJson, nullptr);
  EXPECT_EQ(check_glb_container("f.glb", json_only), 12u + 8u + kJson.size());
  // Bytes after the header's length are not part of the container.
  EXPECT_EQ(check_glb_container("f.glb", both + "trailing"), both.size());
}

TEST(GlbContainer, RejectsBadHeadersAndChunksWithOneLineErrorsNamingTheFile) {
  const std::string good = glb(kJson, &kBin);
  const std::size_t bin_at = 20 + kJson.size();  // BIN chunk header
  EXPECT_EQ(error_of(good.substr(0, 11)), "f.glb: truncated glTF binary (11 bytes, header needs 12)");
  EXPECT_EQ(error_of(glb(kJson, &kBin, 1)), "f.glb: unsupported glTF binary version 1 (expected 2)");
  EXPECT_EQ(error_of(good.substr(0, good.size() - 1)), "f.glb: truncated glTF binary (header says " +
                                                           std::to_string(good.size()) + " bytes, file has " +
                                                           std::to_string(good.size() - 1) + ")");
  std::string short_len = good;
  set_u32(short_len, 8, 16);
  EXPECT_EQ(error_of(short_len), "f.glb: truncated glTF binary (no JSON chunk)");
  std::string not_json = good;
  set_u32(not_json, 16, 0x004E4942);
  EXPECT_EQ(error_of(not_json), "f.glb: first chunk of the glTF binary is not JSON");
  std::string empty_json = good;
  set_u32(empty_json, 12, 0);
  EXPECT_EQ(error_of(empty_json), "f.glb: truncated glTF binary (JSON chunk of 0 bytes)");
  std::string long_json = good;
  set_u32(long_json, 12, static_cast<std::uint32_t>(good.size()));
  EXPECT_EQ(error_of(long_json),
            "f.glb: truncated glTF binary (JSON chunk of " + std::to_string(good.size()) + " bytes)");
  std::string half_header = glb(kJson, nullptr) + "BIN";
  set_u32(half_header, 8, static_cast<std::uint32_t>(half_header.size()));
  EXPECT_EQ(error_of(half_header), "f.glb: truncated glTF binary (incomplete BIN chunk header)");
  std::string not_bin = good;
  set_u32(not_bin, bin_at + 4, 0x4E4F534A);
  EXPECT_EQ(error_of(not_bin), "f.glb: second chunk of the glTF binary is not BIN");
  std::string long_bin = good;
  set_u32(long_bin, bin_at, 12);  // 4 bytes past the file: less than a chunk header
  EXPECT_EQ(error_of(long_bin), "f.glb: truncated glTF binary (BIN chunk of 12 bytes, 8 present)");
  std::string odd_bin = good;
  set_u32(odd_bin, bin_at, 6);
  EXPECT_EQ(error_of(odd_bin), "f.glb: malformed glTF binary (BIN chunk length 6 is not a positive multiple of 4)");
  std::string empty_bin = good;
  set_u32(empty_bin, bin_at, 0);
  EXPECT_EQ(error_of(empty_bin), "f.glb: malformed glTF binary (BIN chunk length 0 is not a positive multiple of 4)");
}

}  // namespace
}  // namespace unfurl::detail
