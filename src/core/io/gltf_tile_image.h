#pragma once
/// A PNG or JPEG file as the texture tile of a glTF export (the two image types glTF 2.0 allows,
/// section 3.9.4). `unfurl flatten --texture FILE.png:MM` and the viewer's export read it this way.
#include <string>

#include "core/io/gltf_flattening.h"

namespace unfurl {

/// The MIME type of an image file's bytes by their signature: "image/png" or "image/jpeg". Throws
/// InvalidInput naming `path` for anything else.
std::string gltf_image_mime(const std::string& bytes, const std::string& path);

/// The file at `path` as a tile image: its bytes as they are, its MIME type (gltf_image_mime) and its
/// file name. Throws IoError naming `path` when it cannot be read, InvalidInput when it is neither
/// PNG nor JPEG.
GltfTileImage read_gltf_tile_image(const std::string& path);

}  // namespace unfurl
