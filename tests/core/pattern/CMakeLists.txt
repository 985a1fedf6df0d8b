# The pattern (src/core/pattern): geometry, nesting and the files as renderers show them.
include(GoogleTest)
pkg_check_modules(STB_TESTS REQUIRED IMPORTED_TARGET stb)
add_executable(unfurl_pattern_tests
  pattern_fixtures.cpp pattern_seams_test.cpp seam_allowance_test.cpp pattern_render_test.cpp nest_pieces_test.cpp seam_match_test.cpp
  pattern_marks_test.cpp overlapping_regions_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/test_paths.cpp)
target_include_directories(unfurl_pattern_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(unfurl_pattern_tests PRIVATE unfurl_pattern PkgConfig::STB_TESTS GTest::gtest GTest::gtest_main)
target_compile_options(unfurl_pattern_tests PRIVATE ${UNFURL_WARNINGS})
target_compile_definitions(unfurl_pattern_tests PRIVATE UNFURL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" UNFURL_BINARY_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(unfurl_pattern_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS pattern)
