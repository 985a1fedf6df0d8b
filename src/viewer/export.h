#pragma once
/// Saving what the viewer shows: the flattened mesh (glTF/GLB with its texture coordinates, OBJ, OFF)
/// and screenshots (PNG). Both are written as `unfurl` writes its outputs (cli::OutputSet): to a
/// temporary file beside the target, renamed onto it only once complete, so a failed save never
/// leaves a truncated file nor replaces a good one.
#include <string>

#include "core/flatten/flattening.h"
#include "core/io/gltf_flattening.h"
#include "render/image.h"
#include "render/texture.h"

namespace unfurl::viewer {

/// What a glTF export carries besides the mesh: the layout (as `unfurl flatten --gltf-layout`) and the
/// texture tile (as `--texture`): the checker of `square_mm` squares (two squares a tile) or, when
/// `image_path` is set, that PNG/JPEG spanning `square_mm` (one tile), as the viewer draws them.
struct GltfChoice {
  GltfLayout layout = GltfLayout::surface;
  double square_mm = 0;    ///< 0: render::default_square of the surface's extent
  std::string image_path;  ///< empty: the checker
};

/// The glTF choice for the texture the viewer shows: its image (`image_path`) when the image is shown,
/// else the checker (plain, stripes and grid have no glTF counterpart: the checker of the same square
/// stands in); the square is the one shown.
GltfChoice shown_gltf_choice(const render::TextureStyle& shown, const std::string& image_path, GltfLayout layout);

/// One line saying what shown_gltf_choice exports, for the panel: "glTF texture: checker of 12.5 mm
/// squares" or "glTF texture: tile.png over 40 mm".
std::string gltf_choice_line(const GltfChoice& choice);

/// Writes the flattening's mesh (3D positions, flat UVs in mm), its format by extension: glTF / GLB as
/// `unfurl flatten` writes them (core/io/gltf_flattening.h: metres, a node per piece, the texture of
/// `gltf` at true size, its layout). Throws InvalidInput for an empty mesh or an image that is neither
/// PNG nor JPEG, cli::UsageError for an extension no mesh writer produces, IoError naming the path for
/// a failed write or an unreadable image (the file at `path`, if any, is then unchanged).
void export_flattening(const Flattening& flat, const std::string& path, const GltfChoice& gltf = {});
/// Writes `image` as PNG to `path` (.png), atomically as export_flattening. Throws as it does.
void save_screenshot(const render::Image& image, const std::string& path);

/// A file name for what is shown that names it and replaces nothing: "<source>_<method><ext>" (the
/// source's file stem or surface name), or "<source>_<method>-2<ext>", -3, ... when taken; in `dir`
/// ("" : the working directory). Characters other than letters, digits, '-', '_' and '.' become '_'.
std::string suggest_output_path(const std::string& source, const std::string& method, const std::string& ext,
                                const std::string& dir = "");

/// `path` when no file has that name, else the first free "stem-2.ext", "stem-3.ext", ... beside it
/// (a stem already ending in "-N" counts on from it).
std::string next_free_path(const std::string& path);

/// The panel's path field: `path` is replaced by `suggestion` when it still holds the previous
/// suggestion (`last_suggestion`), so a name the user typed is kept. Returns the path to show.
std::string follow_suggestion(const std::string& path, const std::string& last_suggestion,
                              const std::string& suggestion);

}  // namespace unfurl::viewer
