# The command-line contract, run against the built tool. (OSMesa's driver-internal leaks are suppressed
# by library in sanitizer builds: src/sanitizer/lsan_suppressions.cpp.)
add_test(NAME cli_contract
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:unfurl> ${PROJECT_BINARY_DIR}/test_scratch/cli
                 $<TARGET_FILE:unfurl_png_check>)
set_tests_properties(cli_contract PROPERTIES LABELS cli TIMEOUT 600)

# What each view of `unfurl render` draws, checked in the PNGs with unfurl_png_check (split halves,
# heat-map colours and legends, pattern pieces).
add_test(NAME cli_render_content
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_content_test.sh $<TARGET_FILE:unfurl>
                 ${PROJECT_BINARY_DIR}/test_scratch/render_content $<TARGET_FILE:unfurl_png_check>)
set_tests_properties(cli_render_content PROPERTIES LABELS "cli;render" TIMEOUT 600)

# The first seed's methods on meshes: --curve's mesh forms (v:..., p:...) and their errors.
add_test(NAME cli_mesh_curve
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mesh_curve_test.sh $<TARGET_FILE:unfurl> ${PROJECT_BINARY_DIR}/test_scratch/mesh_curve)
set_tests_properties(cli_mesh_curve PROPERTIES LABELS cli TIMEOUT 300)

# Curves on meshes: `unfurl curve draw` and `unfurl curve smooth`, their figures and errors.
add_test(NAME cli_curve
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/curve_test.sh $<TARGET_FILE:unfurl> ${PROJECT_BINARY_DIR}/test_scratch/curve)
set_tests_properties(cli_curve PROPERTIES LABELS cli TIMEOUT 300)

# Cutting along the curves of a file (--cuts) and a file's curve as an initial curve (--curve FILE:K).
add_test(NAME cli_cuts
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cuts_test.sh $<TARGET_FILE:unfurl> ${PROJECT_BINARY_DIR}/test_scratch/cuts)
set_tests_properties(cli_cuts PROPERTIES LABELS cli TIMEOUT 300)

# README.md's command-line reference and field table are generated from the programs
# (docs/update_readme.py); this fails when they drift apart.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME readme_reference
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/docs/update_readme.py ${PROJECT_BINARY_DIR} --check)
  set_tests_properties(readme_reference PROPERTIES LABELS cli)
endif()

# Unit tests of the command line's own parts (tests mirror src/cli): the parsers shared with the
# viewer (cli/parse), the output set, the progress bar, the memory check.
add_executable(unfurl_cli_tests
  parse/did_you_mean_test.cpp
  parse/values_test.cpp
  memory_check_test.cpp
  output_file_test.cpp
  progress_bar_test.cpp)
target_link_libraries(unfurl_cli_tests PRIVATE unfurl_cli_lib GTest::gtest GTest::gtest_main)
target_compile_options(unfurl_cli_tests PRIVATE ${UNFURL_WARNINGS})
target_compile_definitions(unfurl_cli_tests PRIVATE UNFURL_BINARY_DIR="${PROJECT_BINARY_DIR}")
include(GoogleTest)
gtest_discover_tests(unfurl_cli_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX cli. PROPERTIES LABELS cli)

# The command-line conventions (issue 12, item 5): --version, help CMD, did-you-mean, `-` for
# standard output, output extensions, the memory estimate, the progress bar (through a pseudo-terminal,
# script(1)), write errors, outputs committed together, distinct outputs, decimal numbers.
add_test(NAME cli_conventions
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/conventions_test.sh $<TARGET_FILE:unfurl> ${PROJECT_BINARY_DIR}/test_scratch/conventions)
set_tests_properties(cli_conventions PROPERTIES LABELS cli TIMEOUT 600)

# Results that check themselves: warnings, the report's problems, --strict (issue 12, item 1).
add_test(NAME cli_problems
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/problems_test.sh $<TARGET_FILE:unfurl> ${PROJECT_BINARY_DIR}/test_scratch/problems)
set_tests_properties(cli_problems PROPERTIES LABELS cli TIMEOUT 600)

# Mesh units (issue 13, item 5): --units mm|cm|m|in scales mesh files into millimetres; STL and PLY
# inputs; refusals for built-in surfaces and misspelt units.
add_test(NAME cli_units
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/units_test.sh $<TARGET_FILE:unfurl> ${PROJECT_BINARY_DIR}/test_scratch/units)
set_tests_properties(cli_units PROPERTIES LABELS cli TIMEOUT 600)

# Surfaces from formulas (issue 16): --surface/--domain/--param, .surface files, faults with columns,
# singular domains, the Moebius band.
add_test(NAME cli_formula
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/formula_test.sh $<TARGET_FILE:unfurl> ${PROJECT_BINARY_DIR}/test_scratch/formula
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_formula PROPERTIES LABELS cli TIMEOUT 300)

# `unfurl flatten --pattern` and --sheet-width: the DXF through ezdxf's audit (python3-ezdxf), its
# layers and outlines against the report, the report's seams and nesting, the flags' refusals.
# Debian's interpreter, the one python3-ezdxf installs into (a pyenv python3 on PATH lacks it).
find_program(UNFURL_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(UNFURL_DEBIAN_PYTHON)
  add_test(NAME cli_pattern
           COMMAND ${UNFURL_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/pattern_cli_test.py $<TARGET_FILE:unfurl>
                   ${PROJECT_BINARY_DIR}/test_scratch/cli_pattern)
  set_tests_properties(cli_pattern PROPERTIES LABELS cli TIMEOUT 300)
endif()

# CAD files (STEP, IGES) on the command line: flatten face by face, --face, the report's cad
# section and seams, info and analyze, and the one-line errors (needs Open CASCADE: UNFURL_CAD).
if(TARGET unfurl_cad_fixtures)
  # The CAD files of both scripts, written once by unfurl_cad_fixtures (a CTest fixture; the scripts
  # only read them and write into their own scratch folders).
  set(UNFURL_CLI_CAD_FILES ${PROJECT_BINARY_DIR}/test_scratch/cli_cad_files)
  add_test(NAME cli_cad_files COMMAND $<TARGET_FILE:unfurl_cad_fixtures> ${UNFURL_CLI_CAD_FILES})
  set_tests_properties(cli_cad_files PROPERTIES LABELS cli FIXTURES_SETUP cli_cad_files)
  add_test(NAME cli_cad
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cad_test.sh $<TARGET_FILE:unfurl> ${PROJECT_BINARY_DIR}/test_scratch/cli_cad
                   ${UNFURL_CLI_CAD_FILES})
  set_tests_properties(cli_cad PROPERTIES LABELS cli TIMEOUT 300 FIXTURES_REQUIRED cli_cad_files)
  # `unfurl render` of a STEP file: the flat and pattern views checked in the PNGs.
  add_test(NAME cli_render_cad
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_cad_test.sh $<TARGET_FILE:unfurl>
                   ${PROJECT_BINARY_DIR}/test_scratch/render_cad $<TARGET_FILE:unfurl_png_check>
                   ${UNFURL_CLI_CAD_FILES})
  set_tests_properties(cli_render_cad PROPERTIES LABELS "cli;render" TIMEOUT 300 FIXTURES_REQUIRED cli_cad_files)
endif()
