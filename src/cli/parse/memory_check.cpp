#include "cli/parse/memory_check.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace unfurl::cli {

std::optional<std::uint64_t> available_memory_bytes() {
  if (const char* env = std::getenv("UNFURL_MEMORY_AVAILABLE")) {
    char* end = nullptr;
    const unsigned long long v = std::strtoull(env, &end, 10);
    if (*env && *end == '\0') return v;
  }
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string key;
    std::uint64_t kb = 0;
    if (s >> key >> kb && key == "MemAvailable:") return kb * 1024;
  }
  const long pages = ::sysconf(_SC_AVPHYS_PAGES), size = ::sysconf(_SC_PAGESIZE);
  if (pages > 0 && size > 0) return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(size);
  return std::nullopt;
}

std::string format_gigabytes(std::uint64_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f GB", static_cast<double>(bytes) / 1e9);
  return buf;
}

void require_memory(std::uint64_t needed, const std::string& what) {
  const auto avail = available_memory_bytes();
  if (!avail || needed <= *avail) return;
  throw InvalidInput(error_message(what, "needs about " + format_gigabytes(needed) + ", more than the " +
                                             format_gigabytes(*avail) + " available"));
}

}  // namespace unfurl::cli
