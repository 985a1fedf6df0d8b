# The CAD faces (src/core/cad): an executable of its own, linking Open CASCADE through unfurl_cad.
add_executable(unfurl_cad_tests cad_test.cpp join_faces_test.cpp cad_fixtures.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/test_paths.cpp ${PROJECT_SOURCE_DIR}/tests/support/flat_fit.cpp)
target_include_directories(unfurl_cad_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(unfurl_cad_tests PRIVATE unfurl_cad GTest::gtest GTest::gtest_main)
target_compile_options(unfurl_cad_tests PRIVATE ${UNFURL_WARNINGS})
target_compile_definitions(unfurl_cad_tests PRIVATE
  UNFURL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  UNFURL_BINARY_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(unfurl_cad_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

# The same models as files, for the command-line test (tests/cli/cad_test.sh).
add_executable(unfurl_cad_fixtures write_cad_fixtures.cpp cad_fixtures.cpp)
target_include_directories(unfurl_cad_fixtures PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(unfurl_cad_fixtures PRIVATE unfurl_cad GTest::gtest)
target_compile_options(unfurl_cad_fixtures PRIVATE ${UNFURL_WARNINGS})
