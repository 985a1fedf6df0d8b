# Renderer tests: OSMesa (llvmpipe) offscreen contexts, pixel-meaning checks and golden images.
add_executable(unfurl_render_tests
  camera_test.cpp
  colormap_test.cpp
  flattening_views_test.cpp
  golden.cpp
  golden_test.cpp
  hud_test.cpp
  image_test.cpp
  mesh_buffers_test.cpp
  scene_test.cpp
  shader_program_test.cpp
  test_meshes.cpp
  texture_test.cpp)
target_include_directories(unfurl_render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(unfurl_render_tests PRIVATE unfurl_render GTest::gtest GTest::gtest_main)
target_compile_options(unfurl_render_tests PRIVATE ${UNFURL_WARNINGS})
target_compile_definitions(unfurl_render_tests PRIVATE
  UNFURL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  UNFURL_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/test_output")

# Mesa's llvmpipe keeps some allocations until exit; LeakSanitizer reports them in sanitizer builds.
# They are suppressed by library (see tests/support/lsan.supp); leaks in our code are still reported.
set(render_test_env "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/support/lsan.supp:print_suppressions=0")
include(GoogleTest)
gtest_discover_tests(unfurl_render_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS render ENVIRONMENT "${render_test_env}")

# The one command that regenerates the golden images in tests/golden (after an intended change):
#   cmake --build build --target update_goldens
add_custom_target(update_goldens
  COMMAND ${CMAKE_COMMAND} -E env UNFURL_UPDATE_GOLDENS=1 "${render_test_env}"
          $<TARGET_FILE:unfurl_render_tests> --gtest_filter=Golden.*
  DEPENDS unfurl_render_tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Regenerating tests/golden/*.png with llvmpipe"
  VERBATIM)

# A PNG checker for the viewer's smoke test (is the screenshot more than one flat colour?).
add_executable(unfurl_png_check png_check.cpp)
target_link_libraries(unfurl_png_check PRIVATE unfurl_render)
target_compile_options(unfurl_png_check PRIVATE ${UNFURL_WARNINGS})

if(TARGET unfurl-viewer)
  find_program(XVFB_RUN xvfb-run)
  if(XVFB_RUN)
    foreach(mode demo obj)
      set(obj_arg "")
      if(mode STREQUAL "obj")
        set(obj_arg -DOBJ=${CMAKE_CURRENT_BINARY_DIR}/test_output/viewer_grid.obj)
      endif()
      add_test(NAME viewer.${mode}_screenshot_under_xvfb
        COMMAND ${CMAKE_COMMAND}
          -DXVFB_RUN=${XVFB_RUN} -DVIEWER=$<TARGET_FILE:unfurl-viewer> -DCHECK=$<TARGET_FILE:unfurl_png_check>
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/test_output/viewer_${mode}.png ${obj_arg}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer_smoke.cmake)
      set_tests_properties(viewer.${mode}_screenshot_under_xvfb PROPERTIES LABELS viewer TIMEOUT 120
        ENVIRONMENT "${render_test_env}")
    endforeach()
  else()
    message(STATUS "xvfb-run not found: the viewer screenshot test is not registered")
  endif()
endif()
