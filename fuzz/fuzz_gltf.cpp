// libFuzzer target of the glTF reader on .gltf input (read_gltf_bytes). The file's folder is the
// working directory, where external buffers are looked up: run it from an empty one (fuzz/run.sh does).
#include "core/io/gltf.h"
#include "fuzz_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return unfurl::fuzz::fuzz_one(data, size, "fuzz.gltf", [](const std::string& b, const std::string& n) {
    return unfurl::read_gltf_bytes(b, n);
  });
}
