#include "support/test_paths.h"

#include <cstdlib>
#include <filesystem>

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
  fs::create_directories(out);
  const std::string cmd = "tar -xzf " + tarball.string() + " -C " + out.string() + " data/meshes 2>/dev/null";
  if (std::system(cmd.c_str()) != 0 || !fs::exists(meshes / "nefertiti.off")) return {};
  return meshes.string();
}

std::string assimp_models_dir() {
  const fs::path p = "/usr/share/assimp/models";
  return fs::exists(p) ? p.string() : std::string{};
}

}  // namespace unfurl::test
