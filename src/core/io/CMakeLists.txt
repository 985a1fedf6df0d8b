target_sources(unfurl_core PRIVATE
  obj.cpp
  text_tokens.cpp
  off.cpp
  stl.cpp
  ply.cpp
  weld_positions.cpp
  length_unit.cpp
  gltf_read.cpp
  gltf_accessors.cpp
  glb_container.cpp
  gltf_write.cpp
  gltf_flattening.cpp
  gltf_tile_image.cpp
  png_encode.cpp
  mesh_file.cpp
  field_csv.cpp
  surface_curves_json.cpp)
# tinygltf (linked by src/core/CMakeLists.txt) is used only in io/ (DESIGN.md). Its implementation is
# Debian's libtinygltf.so: no source here defines TINYGLTF_IMPLEMENTATION.
