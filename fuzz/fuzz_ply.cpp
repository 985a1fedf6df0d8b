// libFuzzer target of the PLY reader (read_ply_bytes).
#include "core/io/ply.h"
#include "fuzz_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return unfurl::fuzz::fuzz_one(
      data, size, "fuzz.ply", [](const std::string& b, const std::string& n) { return unfurl::read_ply_bytes(b, n); });
}
