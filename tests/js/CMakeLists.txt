# The glTF files as third parties see them (issue 15, part 5): the Khronos validator and three.js in
# headless chromium. setup.sh installs npm gltf-validator and three into tests/js/node_modules (offline
# afterwards; not in git); each test skips (exit 77, with the reason) when node, the npm packages or
# chromium are missing.
add_test(NAME gltf_validator
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validate_test.sh $<TARGET_FILE:unfurl> ${PROJECT_BINARY_DIR}/test_scratch/gltf_validator
                 ${PROJECT_BINARY_DIR}/cgal_data)
set_tests_properties(gltf_validator PROPERTIES LABELS "cli;gltf" TIMEOUT 300 SKIP_RETURN_CODE 77)

find_program(UNFURL_NODE node)
if(UNFURL_NODE)
  add_test(NAME gltf_three_js_render
           COMMAND ${UNFURL_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/third_party_render_test.mjs $<TARGET_FILE:unfurl>
                   ${PROJECT_BINARY_DIR}/test_scratch/gltf_three_js)
  set_tests_properties(gltf_three_js_render PROPERTIES LABELS "cli;gltf;third_party_render" TIMEOUT 120
    SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
else()
  add_test(NAME gltf_three_js_render COMMAND ${CMAKE_COMMAND} -E echo "SKIP: node is not installed (setup.sh)")
  set_tests_properties(gltf_three_js_render PROPERTIES LABELS "cli;gltf;third_party_render" SKIP_REGULAR_EXPRESSION "SKIP:")
endif()
