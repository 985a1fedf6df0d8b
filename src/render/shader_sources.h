#pragma once
/// GLSL sources embedded into the binary at build time from shaders/*.vert|*.geom|*.frag by
/// cmake/embed_shaders.cmake (the files stay the single source of truth; the generated .cpp lives in
/// the build tree).
#include <string_view>
#include <vector>

namespace unfurl::render {

/// Source text of the embedded shader file `name` (e.g. "mesh.frag"). Throws GlError naming
/// shaders/<name> if there is no such file.
std::string_view embedded_shader(std::string_view name);

/// Names of all embedded shader files, in the order listed in src/render/CMakeLists.txt.
std::vector<std::string_view> embedded_shader_names();

}  // namespace unfurl::render
