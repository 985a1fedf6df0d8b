// libFuzzer target of the OFF reader (read_off_bytes).
#include "core/io/off.h"
#include "fuzz_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return unfurl::fuzz::fuzz_one(
      data, size, "fuzz.off", [](const std::string& b, const std::string& n) { return unfurl::read_off_bytes(b, n); });
}
