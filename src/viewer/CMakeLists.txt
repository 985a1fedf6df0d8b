# unfurl-viewer: GLFW 3.3 window + Dear ImGui 1.86 (Debian's libimgui-dev, whose prebuilt OpenGL3
# backend loads GL by itself through GLX; fine in a GLFW window). Draws with unfurl_render.
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(Threads REQUIRED)

# The viewer's logic without ImGui or a window (state and GPU uploads, picking, piece list, flatten
# jobs and worker, heat fields, buffer-update planning, options, export), shared with its unit tests
# (tests/viewer; app_state needs a GL context, which they make with OSMesa).
add_library(unfurl_viewer_logic STATIC
  app_state.cpp
  buffer_update.cpp
  curve_actions.cpp
  curve_overlays.cpp
  curve_script.cpp
  curve_smoothing_worker.cpp
  curve_tool.cpp
  draft_curve.cpp
  export.cpp
  field_isolines.cpp
  flatten_job.cpp
  formula_box.cpp
  flatten_worker.cpp
  heat_fields.cpp
  layout.cpp
  mesh_picking.cpp
  overlays.cpp
  pattern_view.cpp
  piece_list.cpp
  picking.cpp
  planar_projection.cpp
  scene_ray.cpp
  viewer_options.cpp)
target_include_directories(unfurl_viewer_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(unfurl_viewer_logic PUBLIC unfurl_cli_parse unfurl_pattern unfurl_render Threads::Threads)
target_compile_options(unfurl_viewer_logic PRIVATE ${UNFURL_WARNINGS})
# CAD files (STEP, IGES) where Open CASCADE was found (unfurl_cad); without it they are refused.
if(TARGET unfurl_cad)
  target_link_libraries(unfurl_viewer_logic PUBLIC unfurl_cad)
endif()

add_executable(unfurl-viewer
  curve_keys.cpp
  glfw_context.cpp
  input.cpp
  keep_libraries_loaded.cpp
  main.cpp
  panels/curve_panel.cpp
  panels/method_panel.cpp
  panels/path_field.cpp
  panels/pattern_panel.cpp
  panels/pieces_panel.cpp
  panels/sidebar.cpp
  panels/stats_panel.cpp
  panels/surface_panel.cpp
  panels/texture_panel.cpp
  panels/view_panel.cpp)
target_include_directories(unfurl-viewer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} /usr/include/imgui/backends)
target_link_libraries(unfurl-viewer PRIVATE unfurl_viewer_logic unfurl_render PkgConfig::GLFW3 PkgConfig::IMGUI
                      ${CMAKE_DL_LIBS})
target_compile_options(unfurl-viewer PRIVATE ${UNFURL_WARNINGS})
set_target_properties(unfurl-viewer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
