# The command-line contract, run against the built tool. `render` and `demo` create OSMesa
# contexts, whose driver-internal allocations LeakSanitizer reports; they are suppressed by library
# (tests/support/lsan.supp), leaks in our code are still reported.
add_test(NAME cli_contract
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:unfurl> ${PROJECT_BINARY_DIR}/test_scratch/cli
                 $<TARGET_FILE:unfurl_png_check>)
set_tests_properties(cli_contract PROPERTIES LABELS cli TIMEOUT 600
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/support/lsan.supp:print_suppressions=0")

# What each view of `unfurl render` draws, checked in the PNGs with unfurl_png_check (split halves,
# heat-map colours and legends, pattern pieces).
add_test(NAME cli_render_content
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_content_test.sh $<TARGET_FILE:unfurl>
                 ${PROJECT_BINARY_DIR}/test_scratch/render_content $<TARGET_FILE:unfurl_png_check>)
set_tests_properties(cli_render_content PROPERTIES LABELS "cli;render" TIMEOUT 600
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/support/lsan.supp:print_suppressions=0")

# README.md's command-line reference and field table are generated from the programs
# (docs/update_readme.py); this fails when they drift apart.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME readme_reference
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/docs/update_readme.py ${PROJECT_BINARY_DIR} --check)
  set_tests_properties(readme_reference PROPERTIES LABELS cli)
endif()
