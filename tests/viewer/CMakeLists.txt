# Unit tests of the viewer's logic without ImGui or a window (src/viewer, target unfurl_viewer_logic):
# picking, the piece list, flatten jobs and the worker, heat fields, buffer-update planning, options.
if(TARGET unfurl_viewer_logic)
  add_executable(unfurl_viewer_tests
    app_state_test.cpp
    buffer_update_test.cpp
    curve_golden_test.cpp
    curve_tool_test.cpp
    export_test.cpp
    field_isolines_test.cpp
    flatten_job_test.cpp
    formula_box_test.cpp
    heat_fields_test.cpp
    latest_job_worker_test.cpp
    layout_test.cpp
    mesh_picking_test.cpp
    mesh_pieces_test.cpp
    pattern_view_test.cpp
    piece_list_test.cpp
    picking_test.cpp
    viewer_options_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/render/golden.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/small_meshes.cpp)
  target_link_libraries(unfurl_viewer_tests PRIVATE unfurl_viewer_logic GTest::gtest GTest::gtest_main)
  # CAD files in the viewer: STEP models written through Open CASCADE (tests/core/cad's fixtures).
  if(TARGET unfurl_cad)
    target_sources(unfurl_viewer_tests PRIVATE cad_source_test.cpp ${PROJECT_SOURCE_DIR}/tests/core/cad/cad_fixtures.cpp)
  endif()
  target_include_directories(unfurl_viewer_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/tests/render)
  # The golden-image comparison of the renderer tests (tests/render/golden.h), for CurveToolGolden.*.
  target_compile_definitions(unfurl_viewer_tests PRIVATE
    UNFURL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    UNFURL_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/test_output")
  target_compile_options(unfurl_viewer_tests PRIVATE ${UNFURL_WARNINGS})
  include(GoogleTest)
  gtest_discover_tests(unfurl_viewer_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX viewer. PROPERTIES LABELS viewer)
  # update_goldens (tests/render) regenerates the viewer's goldens too.
  add_custom_target(update_viewer_goldens
    COMMAND ${CMAKE_COMMAND} -E env UNFURL_UPDATE_GOLDENS=1
            $<TARGET_FILE:unfurl_viewer_tests> --gtest_filter=CurveToolGolden.*
    DEPENDS unfurl_viewer_tests
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    COMMENT "Regenerating the viewer's tests/golden/*.png with llvmpipe"
    VERBATIM)
  if(TARGET update_goldens)
    add_dependencies(update_goldens update_viewer_goldens)
  endif()
endif()
