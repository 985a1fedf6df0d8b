# The `unfurl` command-line tool: a thin layer over unfurl_core, at build/unfurl.
add_subdirectory(parse)
add_library(unfurl_cli_lib STATIC
  cli_args.cpp
  progress_bar.cpp
  input_source.cpp
  report_json.cpp
  cmd_sample.cpp
  cmd_flatten.cpp
  cmd_info.cpp
  cmd_surfaces.cpp
  cmd_demo.cpp
  cmd_render.cpp
  cmd_analyze.cpp
  cmd_curve.cpp
  field_export.cpp
  pattern_output.cpp
  gltf_output.cpp
  texture_spec.cpp
  flatten_run.cpp
  cad_report.cpp
  render_views.cpp)
find_package(Threads REQUIRED)
target_link_libraries(unfurl_cli_lib PUBLIC unfurl_cli_parse unfurl_core unfurl_pattern unfurl_render nlohmann_json::nlohmann_json
                      Threads::Threads)
target_compile_options(unfurl_cli_lib PRIVATE ${UNFURL_WARNINGS})
if(TARGET unfurl_cad)
  target_link_libraries(unfurl_cli_lib PUBLIC unfurl_cad)
endif()

add_executable(unfurl main.cpp)
target_link_libraries(unfurl PRIVATE unfurl_cli_lib)
target_compile_options(unfurl PRIVATE ${UNFURL_WARNINGS})
set_target_properties(unfurl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
