# What `unfurl` and `unfurl-viewer` do alike (parse numbers, grids, parameters, curves; did-you-mean;
# the version; write outputs atomically): one library without GL, so that both programs accept and
# refuse the same texts and never leave a truncated file.
add_library(unfurl_cli_parse STATIC
  did_you_mean.cpp
  face_groups.cpp
  memory_check.cpp
  output_file.cpp
  pattern_values.cpp
  values.cpp)
target_link_libraries(unfurl_cli_parse PUBLIC unfurl_core)
target_compile_definitions(unfurl_cli_parse PUBLIC UNFURL_VERSION="${PROJECT_VERSION}")
target_compile_options(unfurl_cli_parse PRIVATE ${UNFURL_WARNINGS})
