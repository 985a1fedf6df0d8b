#pragma once
/// Whether a path names a CAD file (STEP or IGES), decided by its extension alone: usable without
/// Open CASCADE, so a build without it can still say why it cannot read one.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

namespace unfurl {

/// True for names ending in .step, .stp, .iges or .igs (any case).
inline bool is_cad_file_name(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e == ".step" || e == ".stp" || e == ".iges" || e == ".igs";
}

}  // namespace unfurl
