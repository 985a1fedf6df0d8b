#pragma once
/// How much memory sampling and flattening a grid will take, estimated before allocating it, so that
/// a caller can refuse work that does not fit (the command line compares it with what the OS says is
/// available). Calibrated with /usr/bin/time -v (maximum resident set size) on 500x500 to 2000x2000
/// samples and 200x200 to 1000x1000 flattenings: sampling and writing a mesh ~400 bytes per vertex,
/// the grid methods ~1000, lscm and arap ~4500 (their sparse factorisations), plus ~20 MB of program.
#include <cstdint>

#include "core/flatten/registry.h"

namespace unfurl {

/// Peak bytes of sampling an nu x nv grid and writing it as a mesh file.
std::uint64_t estimate_sample_bytes(long long nu, long long nv);

/// Peak bytes of flattening `vertices` vertices with `method` (sampling, result and report included).
std::uint64_t estimate_flatten_bytes(long long vertices, const MethodInfo& method);

}  // namespace unfurl
