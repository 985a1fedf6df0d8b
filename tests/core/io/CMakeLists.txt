target_sources(unfurl_tests PRIVATE
  obj_test.cpp
  off_test.cpp
  stl_test.cpp
  ply_test.cpp
  gltf_test.cpp
  gltf_flattening_test.cpp
  gltf_corners_test.cpp
  gltf_buffer_test.cpp
  gltf_document_test.cpp
  png_encode_test.cpp
  glb_container_test.cpp
  first_occurrence_ids_test.cpp
  mesh_file_test.cpp
  field_csv_test.cpp
  surface_curves_json_test.cpp
  fuzz_regression_test.cpp)
find_package(ZLIB REQUIRED)  # png_encode_test reads the PNG chunks back with zlib
# The glTF tests check our files with tinygltf's own loader and build test files with nlohmann json.
target_link_libraries(unfurl_tests PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json ZLIB::ZLIB)
