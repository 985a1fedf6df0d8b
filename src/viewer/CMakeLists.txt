# unfurl-viewer: GLFW 3.3 window + Dear ImGui 1.86 (Debian's libimgui-dev, whose prebuilt OpenGL3
# backend loads GL by itself through GLX; fine in a GLFW window). Draws with unfurl_render.
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_executable(unfurl-viewer
  app_state.cpp
  demo_mesh.cpp
  glfw_context.cpp
  heat_fields.cpp
  input.cpp
  keep_libraries_loaded.cpp
  main.cpp
  mesh_pair.cpp
  panels/stats_panel.cpp
  panels/view_panel.cpp)
target_include_directories(unfurl-viewer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} /usr/include/imgui/backends)
target_link_libraries(unfurl-viewer PRIVATE unfurl_render PkgConfig::GLFW3 PkgConfig::IMGUI ${CMAKE_DL_LIBS})
target_compile_options(unfurl-viewer PRIVATE ${UNFURL_WARNINGS})
set_target_properties(unfurl-viewer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
