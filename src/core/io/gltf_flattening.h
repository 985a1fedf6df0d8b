#pragma once
/// The glTF 2.0 export of a flattening, for any glTF viewer: positions in metres (the
/// specification's unit, section 3.4), one node and one mesh per piece named as the pattern names it
/// (chart_name), lit-material normals, a textured material whose texture shows at its true size, and
/// the flat pattern as a second scene when asked.
#include <optional>
#include <string>

#include "core/flatten/flattening.h"

namespace unfurl {

/// Which geometry the export holds.
enum class GltfLayout {
  surface,  ///< the 3D surface: one scene "surface"
  flat,     ///< the flat pattern, pieces at their layout places in the z = 0 plane: one scene "pattern"
  both,     ///< scene 0 "surface" (the default scene) and scene 1 "pattern"
};

/// The names "3d", "flat", "both" of a layout, and back (nullopt for another name).
std::string gltf_layout_name(GltfLayout layout);
std::optional<GltfLayout> gltf_layout_from_name(const std::string& name);

/// An image to use as the texture tile instead of the checker.
struct GltfTileImage {
  std::string bytes;      ///< the file's bytes, embedded as they are
  std::string mime_type;  ///< "image/png" or "image/jpeg"
  std::string name;       ///< the image's name in the file (e.g. its file name)
};

/// Tunables of gltf_flattening_bytes.
struct GltfExportOptions {
  GltfLayout layout = GltfLayout::surface;
  /// The side of one texture tile in flat units (mm for distance-preserving methods): TEXCOORD_0 =
  /// layout UV / tile_mm, so that with the REPEAT sampler one image spans tile_mm. The checker's tile
  /// holds 2 x 2 squares (a checker of square s has tile_mm = 2 s). Must be positive and finite.
  double tile_mm = 20;
  /// The tile image; nullopt: the checker, 2 x 2 squares of the renderer's two colours (render
  /// TextureStyle: light (0.94, 0.94, 0.92) at the tile's lower left, dark (0.16, 0.18, 0.22)).
  std::optional<GltfTileImage> image;
  int checker_square_px = 64;  ///< pixels of one checker square in the checker image (a power of 2)
};

/// The bytes of the glTF export of `f`: binary .glb when `binary`, else .gltf JSON with everything
/// (buffer and images) in one base64 data URI; `name` (the output) appears in errors.
///
/// Per piece (chart k, in chart order): node k and mesh k named chart_name(chart k, k), one TRIANGLES
/// primitive whose vertices are the chart's distinct (vertex, UV) corners, with
/// - POSITION (float VEC3, min/max): the 3D positions in metres (source_V / 1000); in the "pattern"
///   scene the placed flat coordinates (u, v, 0) / 1000 (metres when the flat units are mm);
/// - NORMAL: the unit area-weighted vertex normals of the whole source mesh (0, 0, 1 where they
///   vanish, and on the flat pattern);
/// - TEXCOORD_0: (u, 1 - v) / tile_mm of the placed flat coordinates (glTF's t runs downwards), in tiles
///   (a mirrored chart's, ChartPlacement::mirror, are the mirror image: the texture as it lies on the
///   piece cut face down; its "pattern" triangles are listed counter-clockwise, facing +z);
/// - TEXCOORD_1: the layout normalised into [0, 1]^2 by its bounding box's larger side, aspect kept
///   (for baking);
/// - `_UNFURL_VERTEX` (the source vertex, as assembled_mesh numbers it) and `_UNFURL_UV` (chart k's UV
///   row plus the UV rows of the charts before it), float SCALAR, so read_gltf rebuilds the mesh.
/// One material (pbrMetallicRoughness, metallic 0, roughness 1, double-sided): baseColorTexture = the
/// tile image through TEXCOORD_0 with a REPEAT sampler (trilinear); occlusionTexture = a white 1 x 1
/// placeholder through TEXCOORD_1 (no occlusion: where a baked map goes). Images live in bufferViews.
/// asset.extras.unfurl_texcoord_0_mm = tile_mm tells read_gltf the scale of TEXCOORD_0.
/// Throws InvalidInput for a flattening without a piece, a chart without UVs, a non-finite
/// coordinate, tile_mm not positive, more than 2^24 vertices or UVs, or a .glb of 4 GiB or more.
std::string gltf_flattening_bytes(const Flattening& f, bool binary, const std::string& name,
                                  const GltfExportOptions& opts = {});

}  // namespace unfurl
