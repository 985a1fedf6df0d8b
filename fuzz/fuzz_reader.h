#pragma once
/// The body shared by the fuzz targets: read bytes with one reader, validate what it returns, and treat
/// anything but a clean one-line IoError / InvalidInput naming the input as a crash.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/error.h"
#include "core/mesh/tri_mesh.h"
#include "core/mesh/validate.h"

namespace unfurl::fuzz {

/// Aborts (a libFuzzer crash) when message is not "<name>: <reason>" on one line. (Library internals such
/// as std::out_of_range's "vector::_M_range_check" come as other exception types, which fuzz_one lets
/// escape; the text itself cannot be checked, since messages quote the input.)
inline void require_clean_message(const std::string& message, const std::string& name) {
  const bool named = message.rfind(name + ": ", 0) == 0;
  const bool one_line = message.find('\n') == std::string::npos && message.find('\r') == std::string::npos;
  if (!named || !one_line) {
    std::fprintf(stderr, "unclean error message: [%s]\n", message.c_str());
    std::abort();
  }
}

/// Runs read(bytes, name); a mesh it returns is validated (as `unfurl info` does). Exceptions other than
/// IoError and InvalidInput propagate, which libFuzzer reports as a crash.
template <class Read>
int fuzz_one(const std::uint8_t* data, std::size_t size, const std::string& name, Read&& read) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    const TriMesh mesh = read(bytes, name);
    const ValidationReport report = validate(mesh);
    (void)report.errors();
    (void)report.problems();
  } catch (const IoError& e) {
    require_clean_message(e.what(), name);
  } catch (const InvalidInput& e) {
    require_clean_message(e.what(), name);
  }
  return 0;
}

}  // namespace unfurl::fuzz
