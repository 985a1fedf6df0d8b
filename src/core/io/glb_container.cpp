#include "core/io/glb_container.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>

#include "core/error.h"

namespace unfurl::detail {

namespace {

static_assert(std::endian::native == std::endian::little, "GLB headers are little-endian");

constexpr std::uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A;
constexpr std::uint32_t kChunkBin = 0x004E4942;

std::uint32_t read_u32(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

}  // namespace

bool has_glb_magic(const std::string& bytes) { return bytes.size() >= 4 && read_u32(bytes, 0) == kGlbMagic; }

std::size_t check_glb_container(const std::string& path, const std::string& bytes) {
  auto fail = [&](const std::string& reason) { throw IoError(error_message(path, reason)); };
  if (bytes.size() < 12) {
    fail("truncated glTF binary (" + std::to_string(bytes.size()) + " bytes, header needs 12)");
  }
  const std::uint32_t version = read_u32(bytes, 4), length = read_u32(bytes, 8);
  if (version != 2) {
    fail("unsupported glTF binary version " + std::to_string(version) + " (expected 2)");
  }
  if (length > bytes.size()) {
    fail("truncated glTF binary (header says " + std::to_string(length) + " bytes, file has " +
         std::to_string(bytes.size()) + ")");
  }
  if (length < 20) {
    fail("truncated glTF binary (no JSON chunk)");
  }
  const std::uint32_t json_len = read_u32(bytes, 12), json_type = read_u32(bytes, 16);
  if (json_type != kChunkJson) {
    fail("first chunk of the glTF binary is not JSON");
  }
  if (json_len == 0 || json_len > length - 20) {
    fail("truncated glTF binary (JSON chunk of " + std::to_string(json_len) + " bytes)");
  }
  const std::size_t after = 20 + static_cast<std::size_t>(json_len);
  if (after < length) {
    if (length - after < 8) {
      fail("truncated glTF binary (incomplete BIN chunk header)");
    }
    const std::uint32_t bin_len = read_u32(bytes, after), bin_type = read_u32(bytes, after + 4);
    if (bin_type != kChunkBin) {
      fail("second chunk of the glTF binary is not BIN");
    }
    if (bin_len > length - after - 8) {
      fail("truncated glTF binary (BIN chunk of " + std::to_string(bin_len) + " bytes, " +
           std::to_string(length - after - 8) + " present)");
    }
    if (bin_len < 4 || bin_len % 4 != 0) {
      fail("malformed glTF binary (BIN chunk length " + std::to_string(bin_len) + " is not a positive multiple of 4)");
    }
  }
  return length;
}

void check_glb_buffers(const std::string& path, const std::string& bytes) {
  const std::size_t json_len = read_u32(bytes, 12);
  const nlohmann::json doc = nlohmann::json::parse(bytes.data() + 20, bytes.data() + 20 + json_len, nullptr, false);
  if (!doc.is_object() || !doc.contains("buffers") || !doc["buffers"].is_array()) {
    return;
  }
  const nlohmann::json& buffers = doc["buffers"];
  for (std::size_t i = 0; i < buffers.size(); ++i) {
    const nlohmann::json& b = buffers[i];
    if (b.is_object() && !b.contains("uri") && b.contains("byteLength") && b["byteLength"].is_number() &&
        b["byteLength"] == 0) {
      throw IoError(error_message(
          path, "buffer " + std::to_string(i) + " has byteLength 0 (the BIN chunk buffer must not be empty)"));
    }
  }
}

}  // namespace unfurl::detail
