# The command-line contract, run against the built tool.
add_test(NAME cli_contract
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:unfurl> ${PROJECT_BINARY_DIR}/test_scratch/cli)
set_tests_properties(cli_contract PROPERTIES LABELS cli TIMEOUT 300)
