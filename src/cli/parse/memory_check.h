#pragma once
/// Refusing work that would not fit in memory, before allocating it (the estimate is
/// core/flatten/memory_estimate.h; the memory the machine has is asked of the OS here).
#include <cstdint>
#include <optional>
#include <string>

namespace unfurl::cli {

/// The memory available to a new allocation, in bytes: the environment variable
/// UNFURL_MEMORY_AVAILABLE (bytes; for tests) if set, else MemAvailable of /proc/meminfo, else
/// sysconf's available pages; nullopt when none can be read.
std::optional<std::uint64_t> available_memory_bytes();

/// "24.0 GB" (powers of 10^9, one decimal).
std::string format_gigabytes(std::uint64_t bytes);

/// Throws InvalidInput "<what>: needs about N GB, more than the M GB available" when `needed`
/// exceeds the available memory (nothing when it cannot be read).
void require_memory(std::uint64_t needed, const std::string& what);

}  // namespace unfurl::cli
