#include "core/io/gltf_tile_image.h"

#include <filesystem>

#include "core/error.h"
#include "core/io/mesh_file.h"

namespace unfurl {

std::string gltf_image_mime(const std::string& bytes, const std::string& path) {
  if (bytes.rfind("\x89PNG\r\n\x1a\n", 0) == 0) return "image/png";
  if (bytes.size() >= 3 && bytes.compare(0, 3, "\xFF\xD8\xFF") == 0) return "image/jpeg";
  throw InvalidInput(error_message(path, "is neither PNG nor JPEG (glTF images must be one of them)"));
}

GltfTileImage read_gltf_tile_image(const std::string& path) {
  GltfTileImage img;
  img.bytes = read_file_bytes(path);
  img.mime_type = gltf_image_mime(img.bytes, path);
  img.name = std::filesystem::path(path).filename().string();
  return img;
}

}  // namespace unfurl
