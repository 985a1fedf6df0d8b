# What `unfurl` and `unfurl-viewer` parse alike (numbers, grids, parameters, curves, did-you-mean,
# the version): one library without GL, so that both programs accept and refuse the same texts.
add_library(unfurl_cli_parse STATIC
  did_you_mean.cpp
  values.cpp)
target_link_libraries(unfurl_cli_parse PUBLIC unfurl_core)
target_compile_definitions(unfurl_cli_parse PUBLIC UNFURL_VERSION="${PROJECT_VERSION}")
target_compile_options(unfurl_cli_parse PRIVATE ${UNFURL_WARNINGS})
