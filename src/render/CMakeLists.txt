# unfurl_render: OpenGL 3.3 core renderer (namespace unfurl::render). Draws into whatever framebuffer
# the current context offers; the OSMesa backend (offscreen) lives here, the GLFW one in the viewer.
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)  # Debian's libstb: implementations in libstb.so

# shaders/ is the single source of truth; the files are embedded as raw string literals at build time.
set(UNFURL_SHADERS
  mesh.vert
  mesh.frag
  line.vert
  line.geom
  line.frag
  overlay.vert
  overlay.frag)
set(shader_files "")
foreach(s IN LISTS UNFURL_SHADERS)
  list(APPEND shader_files ${PROJECT_SOURCE_DIR}/shaders/${s})
endforeach()
string(REPLACE ";" "," shader_arg "${UNFURL_SHADERS}")
set(embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${embedded_cpp}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders -DSHADERS=${shader_arg}
          -DOUTPUT=${embedded_cpp} -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${shader_files} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders/*.vert|geom|frag"
  VERBATIM)

add_library(unfurl_render STATIC
  camera.cpp
  colormap.cpp
  field_style.cpp
  framebuffer.cpp
  gl_context.cpp
  gl_name.cpp
  hud.cpp
  hud_font.cpp
  image.cpp
  line_buffers.cpp
  mesh_buffers.cpp
  placed_mesh.cpp
  osmesa_context.cpp
  renderer.cpp
  scene.cpp
  shader_program.cpp
  texture.cpp
  ${embedded_cpp})
target_include_directories(unfurl_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(unfurl_render
  PUBLIC unfurl_core glad glm::glm
  PRIVATE PkgConfig::OSMESA PkgConfig::STB)
target_compile_options(unfurl_render PRIVATE ${UNFURL_WARNINGS})
