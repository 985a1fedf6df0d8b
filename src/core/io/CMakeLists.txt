target_sources(unfurl_core PRIVATE
  obj.cpp
  text_tokens.cpp
  off.cpp
  gltf.cpp
  mesh_file.cpp
  field_csv.cpp)
# tinygltf lives only in io/ (DESIGN.md); nlohmann json writes the glTF documents.
target_link_libraries(unfurl_core PRIVATE nlohmann_json::nlohmann_json)
