#pragma once
/// The version printed by `unfurl --version` and `unfurl-viewer --version` (CMake's project version).

namespace unfurl::cli {

#ifndef UNFURL_VERSION
#error "UNFURL_VERSION is defined by src/cli/parse/CMakeLists.txt"
#endif

/// "0.1.0": the project version of CMakeLists.txt.
inline constexpr const char* kVersion = UNFURL_VERSION;

}  // namespace unfurl::cli
