# unfurl_core: surfaces, meshes, IO, flattening and analysis. Eigen only (tinygltf, nlohmann json and zlib inside io/).
# No GL, no window. Each folder adds its own sources with target_sources.
add_library(unfurl_core STATIC error.cpp closest_name.cpp)
target_include_directories(unfurl_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
find_package(ZLIB REQUIRED)  # io/png_encode.cpp: the texture tiles of the glTF export
target_link_libraries(unfurl_core PUBLIC Eigen3::Eigen PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json ZLIB::ZLIB)
target_compile_options(unfurl_core PRIVATE ${UNFURL_WARNINGS})
add_subdirectory(surface)
add_subdirectory(mesh)
add_subdirectory(io)
add_subdirectory(flatten)
add_subdirectory(analysis)
add_subdirectory(geometry)
add_subdirectory(curves)
add_subdirectory(pattern)
