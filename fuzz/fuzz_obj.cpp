// libFuzzer target of the OBJ reader (read_obj_bytes).
#include "core/io/obj.h"
#include "fuzz_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return unfurl::fuzz::fuzz_one(
      data, size, "fuzz.obj", [](const std::string& b, const std::string& n) { return unfurl::read_obj_bytes(b, n); });
}
