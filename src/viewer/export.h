#pragma once
/// Saving what the viewer shows: the flattened mesh (glTF/GLB with its texture coordinates, OBJ, OFF)
/// (screenshots go through render::write_png).
#include <string>

#include "core/flatten/flattening.h"

namespace unfurl::viewer {

/// Writes the flattening's mesh (3D positions, flat UVs in mm) with core write_mesh, by extension.
/// Throws InvalidInput for an empty mesh, IoError for an unknown extension or a failed write.
void export_flattening(const Flattening& flat, const std::string& path);

}  // namespace unfurl::viewer
