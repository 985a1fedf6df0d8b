#include "core/flatten/memory_estimate.h"

namespace unfurl {

namespace {
constexpr double kProgramBytes = 20e6;
constexpr double kSampleBytesPerVertex = 400;
}  // namespace

std::uint64_t estimate_sample_bytes(long long nu, long long nv) {
  return static_cast<std::uint64_t>(kProgramBytes + kSampleBytesPerVertex * static_cast<double>(nu) * nv);
}

std::uint64_t estimate_flatten_bytes(long long vertices, const MethodInfo& method) {
  return static_cast<std::uint64_t>(kProgramBytes + method.bytes_per_vertex * static_cast<double>(vertices));
}

}  // namespace unfurl
