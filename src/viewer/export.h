#pragma once
/// Saving what the viewer shows: the flattened mesh (glTF/GLB with its texture coordinates, OBJ, OFF)
/// (screenshots go through render::write_png).
#include <string>


#include "core/flatten/flattening.h"

namespace unfurl::viewer {

/// Writes the flattening's mesh (3D positions, flat UVs in mm) with core write_mesh, by extension.
/// Throws InvalidInput for an empty mesh, IoError for an unknown extension or a failed write.
void export_flattening(const Flattening& flat, const std::string& path);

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
