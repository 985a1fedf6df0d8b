// Inputs found by the fuzz targets (fuzz/README.md), each once a crash, hang or huge allocation, and the
// seed corpus as a whole: every one must load or fail with one line naming the file.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/error.h"
#include "core/io/gltf.h"
#include "core/io/io_test_helpers.h"
#include "core/io/mesh_file.h"
#include "support/test_paths.h"

namespace unfurl {
namespace {

using nlohmann::json;
using test::thrown_message;
using test::write_scratch;

/// A GLB of a JSON document (space-padded) and a BIN chunk, lengths as the layout says.
std::string glb(const json& doc, const std::string& bin) {
  std::string js = doc.dump();
  while (js.size() % 4) js += ' ';
  std::string out;
  auto u32 = [&out](std::uint32_t x) { out.append(reinterpret_cast<const char*>(&x), 4); };
  u32(0x46546C67);
  u32(2);
  u32(static_cast<std::uint32_t>(12 + 8 + js.size() + 8 + bin.size()));
  u32(static_cast<std::uint32_t>(js.size()));
  u32(0x4E4F534A);
  out += js;
  u32(static_cast<std::uint32_t>(bin.size()));
  u32(0x004E4942);
  out += bin;
  return out;
}

/// One triangle: a buffer of byte_length bytes (declared), a view of 36 bytes, POSITION of count vertices.
json triangle(std::size_t byte_length, std::size_t count = 3) {
  return {{"asset", {{"version", "2.0"}}},
          {"buffers", {{{"byteLength", byte_length}}}},
          {"bufferViews", {{{"buffer", 0}, {"byteLength", 36}}}},
          {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", count}, {"type", "VEC3"}}}},
          {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}}}}}}},
          {"nodes", {{{"mesh", 0}}}},
          {"scenes", {{{"nodes", {0}}}}}};
}

const std::string kTriangleBin = [] {
  const float p[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  return std::string(reinterpret_cast<const char*>(p), sizeof p);
}();

// Found by fuzz_glb (seed made_zero_byte_length.glb): tinygltf threw std::out_of_range,
// "vector::_M_range_check: __n (which is 0) >= this->size() (which is 0)", which reached the user.
TEST(FuzzRegression, GlbBufferOfByteLengthZeroIsAnIoErrorNamingTheFile) {
  ASSERT_EQ(read_gltf(write_scratch("fuzz", "ok.glb", glb(triangle(36), kTriangleBin))).num_faces(), 1);
  const std::string path = write_scratch("fuzz", "zero.glb", glb(triangle(0), kTriangleBin));
  const std::string m = thrown_message<IoError>([&] { read_gltf(path); });
  EXPECT_EQ(m, path + ": buffer 0 has byteLength 0 (the BIN chunk buffer must not be empty)");
}

// Found while fuzzing, by reading the accessor code: an accessor without bufferView is all zeros, and
// 16777215 such POSITION vertices (with TEXCOORD_0) took about 900 MB and seconds from a 300-byte file.
TEST(FuzzRegression, ZeroFilledAccessorsCannotOutgrowTheFile) {
  json doc = {{"asset", {{"version", "2.0"}}},
              {"accessors",
               {{{"componentType", 5126}, {"count", 16777215}, {"type", "VEC3"}},
                {{"componentType", 5126}, {"count", 16777215}, {"type", "VEC2"}}}},
              {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 1}}}}}}}}}};
  const std::string path = write_scratch("fuzz", "zeros.gltf", doc.dump());
  EXPECT_ONE_LINE_ERROR(thrown_message<InvalidInput>([&] { read_gltf(path); }), path + ": ",
                        "mesh 0 primitive 0 POSITION (accessor 0) has 16777215 elements but no bufferView");
  // A few zero-filled elements are still read (the glTF default for an accessor without data).
  doc["accessors"][0]["count"] = 3;
  doc["accessors"][1]["count"] = 3;
  const TriMesh m = read_gltf(write_scratch("fuzz", "zeros3.gltf", doc.dump()), {.weld_by_position = false});
  EXPECT_EQ(m.num_vertices(), 3);
  EXPECT_EQ(m.num_faces(), 1);
}

// Found while fuzzing, by reading tinygltf's file callbacks: an external buffer naming a directory
// printed "unfurl: std::bad_alloc" (tinygltf sized it with ifstream::tellg), without the file's name.
TEST(FuzzRegression, ExternalBufferThatIsNotARegularFileIsAnIoErrorNamingTheFile) {
  json doc = triangle(36);
  doc["buffers"][0]["uri"] = "folder";
  const std::string path = write_scratch("fuzz", "dirbuffer.gltf", doc.dump());
  std::filesystem::create_directories(test::scratch_dir("fuzz") + "/folder");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_gltf(path); }),
                        path + ": cannot load glTF: ", "folder : not a regular file");
  // A regular file next to it is still read.
  write_scratch("fuzz", "triangle.bin", kTriangleBin);
  doc["buffers"][0]["uri"] = "triangle.bin";
  EXPECT_EQ(read_gltf(write_scratch("fuzz", "filebuffer.gltf", doc.dump())).num_faces(), 1);
}

/// Every file of a corpus folder, read under its own name.
void expect_loads_or_fails_cleanly(const std::string& folder) {
  namespace fs = std::filesystem;
  ASSERT_TRUE(fs::is_directory(folder)) << folder;
  int files = 0;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(folder)) {
    if (!e.is_regular_file()) continue;
    ++files;
    const std::string path = e.path().string();
    SCOPED_TRACE(path);
    try {
      read_mesh(path);
    } catch (const IoError& err) {
      EXPECT_ONE_LINE_ERROR(std::string(err.what()), path + ": ", "");
    } catch (const InvalidInput& err) {
      EXPECT_ONE_LINE_ERROR(std::string(err.what()), path + ": ", "");
    }
  }
  EXPECT_GT(files, 0) << folder;
}

TEST(FuzzRegression, EverySeedAndFoundInputLoadsOrFailsWithAOneLineErrorNamingIt) {
  for (const char* format : {"obj", "off", "gltf", "glb", "stl", "ply"}) {
    expect_loads_or_fails_cleanly(test::source_path(std::string("fuzz/corpus/") + format));
  }
}

}  // namespace
}  // namespace unfurl
