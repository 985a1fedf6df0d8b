// libFuzzer target of the STL reader (read_stl_bytes).
#include "core/io/stl.h"
#include "fuzz_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return unfurl::fuzz::fuzz_one(
      data, size, "fuzz.stl", [](const std::string& b, const std::string& n) { return unfurl::read_stl_bytes(b, n); });
}
