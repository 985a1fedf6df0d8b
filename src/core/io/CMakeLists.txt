# The readers and writers the fuzz build compiles too (reader_sources.cmake: the io/ ones here; the
# others are in their own folders' lists).
include(${CMAKE_CURRENT_SOURCE_DIR}/reader_sources.cmake)
foreach(f IN LISTS UNFURL_READER_SOURCES)
  if(f MATCHES "^io/")
    target_sources(unfurl_core PRIVATE ${PROJECT_SOURCE_DIR}/src/core/${f})
  endif()
endforeach()
target_sources(unfurl_core PRIVATE
  gltf_flattening.cpp
  gltf_tile_image.cpp
  png_encode.cpp
  field_csv.cpp
  surface_curves_json.cpp)
# tinygltf (linked by src/core/CMakeLists.txt) is used only in io/ (DESIGN.md). Its implementation is
# Debian's libtinygltf.so: no source here defines TINYGLTF_IMPLEMENTATION.
