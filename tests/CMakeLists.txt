# One GoogleTest executable for the core (tests mirror src/); each folder adds its sources.
add_executable(unfurl_tests support/test_paths.cpp)
target_include_directories(unfurl_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(unfurl_tests PRIVATE unfurl_core GTest::gtest GTest::gtest_main)
target_compile_options(unfurl_tests PRIVATE ${UNFURL_WARNINGS})
target_compile_definitions(unfurl_tests PRIVATE
  UNFURL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  UNFURL_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_subdirectory(support)
add_subdirectory(core/surface)
add_subdirectory(core/mesh)
add_subdirectory(core/io)
add_subdirectory(core/flatten)
add_subdirectory(core/analysis)
add_subdirectory(core/geometry)
add_subdirectory(core/curves)
add_subdirectory(core/pattern)
include(GoogleTest)
gtest_discover_tests(unfurl_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

add_subdirectory(render)
add_subdirectory(cli)
add_subdirectory(viewer)
add_subdirectory(js)
