#pragma once
/// `unfurl flatten --out FILE.glb|.gltf`: the glTF export of the flattening (core/io/gltf_flattening.h)
/// with the texture and layout the flags choose.
#include <string>
#include <vector>

#include "cli/cli_args.h"
#include "core/flatten/flattening.h"

namespace unfurl::cli {

/// Valued flags of the glTF export: --texture, --gltf-layout.
std::vector<std::string> gltf_valued_flags();

/// Help lines of those flags.
extern const char* const kGltfHelp;

/// Checks the glTF flags before any work: UsageError for a value that is not checker[:MM] or an
/// image (PNG/JPEG) [:MM], a layout not 3d|flat|both, or either flag without --out FILE.gltf|.glb;
/// IoError for an image file that cannot be read.
void check_gltf_flags(const ParsedArgs& a, const std::string& out);

/// The bytes of `out` (a .gltf or .glb path): gltf_flattening_bytes of `f` with the tile of
/// --texture (checker:MM, a checker of MM squares: a tile of 2 MM; IMAGE:MM, one image over MM; without
/// MM the square `unfurl render` chooses, render::default_square) and the layout of --gltf-layout.
std::string gltf_output_bytes(const Flattening& f, const ParsedArgs& a, const std::string& out);

/// The checker square `unfurl render` chooses for `f` by default: render::default_square of the
/// surface's largest extent (mm), or of the UV layout's when the flat coordinates are not in mm.
double default_checker_square(const Flattening& f);


}  // namespace unfurl::cli
