# The mesh readers and writers' sources, relative to src/core/: unfurl_core compiles them
# (src/core/io/CMakeLists.txt) and the fuzz build compiles them again with libFuzzer's flags
# (fuzz/CMakeLists.txt), so a file split out of a reader reaches both.
set(UNFURL_READER_SOURCES
  error.cpp
  io/obj.cpp
  io/text_tokens.cpp
  io/off.cpp
  io/stl.cpp
  io/ply.cpp
  io/weld_positions.cpp
  io/length_unit.cpp
  io/gltf_read.cpp
  io/gltf_accessors.cpp
  io/glb_container.cpp
  io/gltf_write.cpp
  io/gltf_corners.cpp
  io/gltf_document.cpp
  io/mesh_file.cpp
  mesh/topology.cpp
  mesh/validate.cpp)
