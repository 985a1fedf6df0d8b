#include "support/test_paths.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace fs = std::filesystem;

namespace unfurl::test {

std::string source_path(const std::string& rel) { return std::string(UNFURL_SOURCE_DIR) + "/" + rel; }

std::string scratch_dir(const std::string& name) {
  fs::path p = fs::path(UNFURL_BINARY_DIR) / "test_scratch" / name;
  fs::create_directories(p);
  return p.string();
}

std::string cgal_mesh_dir() {
  const fs::path tarball = "/usr/share/doc/libcgal-dev/data.tar.gz";
  const fs::path out = fs::path(UNFURL_BINARY_DIR) / "cgal_data";
  const fs::path meshes = out / "data" / "meshes";
  if (fs::exists(meshes / "nefertiti.off")) return meshes.string();
  if (!fs::exists(tarball)) return {};
  // ctest runs tests in parallel: each process extracts into a folder of its own and renames it into
  // place, which is atomic and fails once another process has done it, so no test ever reads a
  // half-extracted file or skips because another's tar was still writing.
  const fs::path tmp = out / ("extracting-" + std::to_string(getpid()));
  fs::create_directories(tmp);
  const std::string cmd = "tar -xzf " + tarball.string() + " -C " + tmp.string() + " data/meshes 2>/dev/null";
  std::error_code ec;
  if (std::system(cmd.c_str()) == 0) fs::rename(tmp / "data", out / "data", ec);
  fs::remove_all(tmp, ec);
  return fs::exists(meshes / "nefertiti.off") ? meshes.string() : std::string{};
}

std::string assimp_models_dir() {
  const fs::path p = "/usr/share/assimp/models";
  return fs::exists(p) ? p.string() : std::string{};
}

}  // namespace unfurl::test
