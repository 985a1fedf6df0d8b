# Renderer tests: OSMesa (llvmpipe) offscreen contexts, pixel-meaning checks and golden images.
add_executable(unfurl_render_tests
  camera_test.cpp
  colormap_test.cpp
  field_style_test.cpp
  flattening_views_test.cpp
  gl_name_test.cpp
  golden.cpp
  golden_breakage_test.cpp
  golden_test.cpp
  hud_test.cpp
  image_test.cpp
  mesh_buffers_test.cpp
  pattern_view_test.cpp
  placed_mesh_test.cpp
  render_region_test.cpp
  scene_test.cpp
  shader_program_test.cpp
  test_meshes.cpp
  texture_test.cpp)
target_include_directories(unfurl_render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(unfurl_render_tests PRIVATE unfurl_render unfurl_pattern GTest::gtest GTest::gtest_main)
target_compile_options(unfurl_render_tests PRIVATE ${UNFURL_WARNINGS})
target_compile_definitions(unfurl_render_tests PRIVATE
  UNFURL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  UNFURL_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/test_output")

# Mesa's llvmpipe keeps some allocations until exit; sanitizer builds suppress them by library
# (src/sanitizer/lsan_suppressions.cpp); leaks in our code are still reported.
include(GoogleTest)
gtest_discover_tests(unfurl_render_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS render)

# The one command that regenerates the golden images in tests/golden (after an intended change); the
# goldens are compared in golden_test.cpp (Golden.*), flattening_views_test.cpp and pattern_view_test.cpp
# (FlatteningViews.*):
#   cmake --build build --target update_goldens
add_custom_target(update_goldens
  COMMAND ${CMAKE_COMMAND} -E env UNFURL_UPDATE_GOLDENS=1
          $<TARGET_FILE:unfurl_render_tests> --gtest_filter=Golden.*:FlatteningViews.*
  DEPENDS unfurl_render_tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Regenerating tests/golden/*.png with llvmpipe"
  VERBATIM)

# A PNG checker for the viewer's smoke test (is the screenshot more than one flat colour?).
add_executable(unfurl_png_check png_check.cpp png_content.cpp)
target_link_libraries(unfurl_png_check PRIVATE unfurl_render)
target_compile_options(unfurl_png_check PRIVATE ${UNFURL_WARNINGS})

if(TARGET unfurl-viewer)
  find_program(XVFB_RUN xvfb-run)
  if(XVFB_RUN)
    set(viewer_out ${CMAKE_CURRENT_BINARY_DIR}/test_output)
    file(MAKE_DIRECTORY ${viewer_out})
    set(viewer_bad_obj ${viewer_out}/viewer_bad.obj)
    set(viewer_image ${PROJECT_SOURCE_DIR}/tests/golden/cone_split_geodesic.png)
    file(WRITE ${viewer_bad_obj} "v 0 0 0\nv 1 0 0\nf 1 2 7\n")
    set(viewer_closed_obj ${viewer_out}/viewer_tetrahedron.obj)  # a mesh: geodesic (grids only) refuses it
    file(WRITE ${viewer_closed_obj} "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n")
    # Cases "name~arguments ('|' separated)~png check arguments~expected stdout (regex)". The png
    # checks look at the scene region right of the sidebar (viewer_smoke.cmake passes --region); most
    # cases hide the panels, which gives the whole window to the scene.
    set(viewer_cases
      "default_cone_with_panels~--size|1280x800~64|--textured-halves|--sidebar~scene region 360,0 920x800.*geodesic: 1 pieces.*msaa 4"
      "split_beside_sidebar~--surface|shoe-last|--method|relax|--size|1280x800~16|--textured-halves|--sidebar~relax: [0-9]+ pieces"
      "heat_legend_in_scene_region~--surface|hemisphere|--heat|gauss|--size|1280x800~64|--legend|diverging|--sidebar~scene region 360,0 920x800"
      "click_beside_sidebar_picks_a_piece~--surface|sphere|--no-auto|--click|840,300|--size|1000x600~16|--textured-halves|--sidebar~picked u="
      "click_at_300_300_without_panels_picks~--surface|sphere|--no-auto|--click|300,300|--size|1000x600|--hide-panels~16|--textured-halves~picked [uv]="
      "click_picks_a_piece~--surface|sphere|--no-auto|--click|750,300|--size|1000x600|--hide-panels~16|--textured-halves~picked [uv]="
      "pick_flag_with_relax~--surface|torus|--method|relax|--pick|u=10|--size|1000x600|--hide-panels~16|--textured-halves~relax: [0-9]+ pieces"
      "reflatten_rewrites_only_uvs~--surface|sphere|--method|relax|--pick|u=8|--reflatten-iterations|0|--size|1000x600|--hide-panels~16|--textured-halves~uploaded 0 of [0-9]+ pieces [(]0 faces[)], UVs rewritten [1-9]"
      "reflatten_threshold_grows_the_clicked_piece~--surface|sphere|--no-auto|--click|750,300|--reflatten-threshold|0.2|--size|1000x600|--hide-panels~16|--textured-halves~picked u=55.*geodesic: 1 pieces, 496 triangles.*geodesic: 1 pieces, 1116 triangles"
      "stripes_texture~--surface|cylinder|--texture|stripes|--square|20|--size|1000x600|--hide-panels~16|--textured-halves~geodesic: 1 pieces"
      "image_texture~--surface|cylinder|--texture|${viewer_image}|--square|20|--size|1000x600|--hide-panels~64~geodesic: 1 pieces"
      "msaa_off_still_textured~--surface|cone|--msaa|0|--size|1000x600|--hide-panels~16|--textured-halves~GL_RENDERER .*, msaa 0"
      "lscm_hemisphere_textured~--surface|hemisphere|--method|lscm|--size|1000x600|--hide-panels~16|--textured-halves~lscm: 1 pieces"
      "cone_revolution~--surface|cone|--method|revolution|--size|1000x600|--hide-panels~16|--textured-halves~revolution: [0-9]+ pieces"
      "pattern_heat~--surface|shoe-last|--method|relax|--view|pattern|--heat|conformal|--size|1000x600|--hide-panels~16|--legend|viridis~relax: [0-9]+ pieces")
    foreach(surface cylinder cone hemisphere sphere torus landscape shoe-last)
      list(APPEND viewer_cases
        "${surface}_split_textured~--surface|${surface}|--method|geodesic|--size|1000x600|--hide-panels~16|--textured-halves~geodesic: [0-9]+ pieces")
    endforeach()
    # One Xvfb run of unfurl-viewer through viewer_smoke.cmake; extra arguments are -D definitions
    # (ARGS, CHECK_ARGS, EXPECT_OUTPUT, EXPECT_FAIL, OUT, OBJ, REOPEN).
    function(viewer_test name)
      add_test(NAME viewer.${name}_under_xvfb
        COMMAND ${CMAKE_COMMAND}
          -DXVFB_RUN=${XVFB_RUN} -DVIEWER=$<TARGET_FILE:unfurl-viewer> -DCHECK=$<TARGET_FILE:unfurl_png_check>
          ${ARGN} -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer_smoke.cmake)
      set_tests_properties(viewer.${name}_under_xvfb PROPERTIES LABELS viewer TIMEOUT 120)
    endfunction()
    foreach(case IN LISTS viewer_cases)
      string(REPLACE "~" ";" fields "${case}")
      list(GET fields 0 name)
      list(GET fields 1 args)
      list(GET fields 2 check)
      list(GET fields 3 expect)
      viewer_test(${name} -DOUT=${viewer_out}/viewer_${name}.png -DARGS=${args} -DCHECK_ARGS=${check}
        -DEXPECT_OUTPUT=${expect})
    endforeach()
    viewer_test(obj_mesh_file_screenshot -DOUT=${viewer_out}/viewer_obj.png -DOBJ=${viewer_out}/viewer_grid.obj
      -DEXPECT_OUTPUT=catmull:)
    # Piece tools on a mesh file (issue 13, part 8), on viewer_smoke's wavy 21 x 13 grid (vertex (i, j)
    # is j 21 + i): a picked vertex path and three clicked points grow a piece, drawn with its initial
    # curve (blue 1A73F2) and parallels (orange FF8C00); a threshold drag re-grows it; the sidebar fits.
    viewer_test(mesh_pick_draws_curve_and_parallels -DOUT=${viewer_out}/viewer_mesh_pick.png
      -DOBJ=${viewer_out}/viewer_grid_pick.obj
      "-DARGS=--method|geodesic|--pick|v:24,41|--threshold|0.2|--view|flat|--size|1000x600|--hide-panels"
      "-DCHECK_ARGS=16|--colour|FF8C00|0.0005|--colour|1A73F2|0.0003"
      "-DEXPECT_OUTPUT=piece 0: initial curve v:24,25,[.][.][.],41 [(]18 vertices[)], [1-9][0-9]* parallels")
    viewer_test(mesh_clicks_grow_a_piece -DOUT=${viewer_out}/viewer_mesh_clicks.png
      -DOBJ=${viewer_out}/viewer_grid_clicks.obj
      "-DARGS=--method|geodesic|--click|300,295|--click|500,330|--click|640,440|--threshold|0.2|--view|flat|--size|1000x600|--hide-panels"
      "-DCHECK_ARGS=16|--colour|FF8C00|0.0005|--colour|1A73F2|0.0003"
      "-DEXPECT_OUTPUT=clicked vertex [0-9]+.*picked v:[0-9]+,[0-9]+,[0-9]+\n.*piece 0: initial curve v:[0-9,.]+ [(][0-9]+ vertices[)], [1-9][0-9]* parallels")
    viewer_test(mesh_threshold_drag_regrows_the_picked_piece -DOBJ=${viewer_out}/viewer_grid_drag.obj
      "-DARGS=--method|geodesic|--pick|v:24,41|--no-auto|--threshold|0.01|--reflatten-threshold|0.2|--frames|2"
      "-DEXPECT_OUTPUT=first: geodesic: 1 pieces, 7 triangles.*result: geodesic: 1 pieces, 138 triangles")
    viewer_test(sidebar_fits_with_mesh_pieces_and_isolines -DOBJ=${viewer_out}/viewer_grid_sidebar.obj
      "-DARGS=--method|relax|--pick|v:24,41|--isolines|distance|--frames|3"
      "-DEXPECT_OUTPUT=isolines of distance: 10 levels, [1-9][0-9]* segments.*sidebar overflow 0 px")
    # Isolines of a vertex field over the surface (issue 14, part 5), in magenta CC1AB3.
    viewer_test(isolines_of_gauss_on_the_torus -DOUT=${viewer_out}/viewer_isolines.png
      "-DARGS=--surface|torus|--isolines|gauss|--isoline-levels|8|--size|1000x600|--hide-panels"
      "-DCHECK_ARGS=16|--textured-halves|--colour|CC1AB3|0.002"
      "-DEXPECT_OUTPUT=isolines of gauss: 8 levels, [1-9][0-9]* segments")
    # The curve tool (issue 14, part 5) on viewer_smoke's wavy grid: four clicked surface points joined
    # by shortest paths into a closed curve (amber F2BF00) and its smoothing within 4 mm (green
    # 00A64D), cut along and flattened by lscm, the seams red; the curves saved, then read back by
    # --cuts, which cuts the same way at start (as `unfurl flatten --cuts`).
    set(viewer_curves ${viewer_out}/viewer_curve_tool.json)
    viewer_test(curve_tool_clicks_smooths_and_cuts -DOUT=${viewer_out}/viewer_curve_tool.png
      -DOBJ=${viewer_out}/viewer_grid_curves.obj
      "-DARGS=--method|lscm|--curve-tool|--click|380,300|--click|520,290|--click|600,350|--click|470,370|--close-curve|--cut-curves|--max-deviation|4|--save-curves|${viewer_curves}|--view|flat|--size|1000x600|--hide-panels"
      "-DCHECK_ARGS=16|--colour|F2BF00|0.0003|--colour|00A64D|0.0001|--colour|DB1F1A|0.001"
      "-DEXPECT_OUTPUT=curve point 380,300: [(][-0-9., ]+[)] on (vertex|edge|face) .*saved 1 curve[(]s[)] to .*curve 0 [(]curve 0[)]: closed, 4 picks, jagged [0-9]+ points, smoothed [0-9]+ points in [0-9]+ steps of [0-9]+ sweeps [(]converged[)], deviation [0-9.]+ of 4 mm.*cut along 1 curve[(]s[)] into 2 piece[(]s[)]: [1-9][0-9]* seam edges, all open")
    set_tests_properties(viewer.curve_tool_clicks_smooths_and_cuts_under_xvfb PROPERTIES FIXTURES_SETUP viewer_curves)
    # --monotone (the curve panel's checkbox) reaches the smoothing: the same four clicks, the curve
    # smoothed in the monotone mode (one sweep per step), whose turning rose in none of its steps.
    viewer_test(curve_tool_monotone_turning_never_rises -DOBJ=${viewer_out}/viewer_grid_monotone.obj
      "-DARGS=--method|lscm|--curve-tool|--click|380,300|--click|520,290|--click|600,350|--click|470,370|--close-curve|--max-deviation|4|--monotone|--save-curves|${viewer_out}/viewer_curve_monotone.json|--view|flat|--size|1000x600|--hide-panels|--frames|2"
      "-DEXPECT_OUTPUT=curve 0 [(]curve 0[)]: closed, 4 picks, jagged [0-9]+ points, smoothed [0-9]+ points in [0-9]+ steps of [0-9]+ sweeps [(]converged[)], deviation [0-9.]+ of 4 mm, turning [0-9.e+-]+ -> [0-9.e+-]+ rad, rose in 0 of [1-9][0-9]* steps.*balance 0, monotone")
    viewer_test(cuts_flag_cuts_along_the_saved_curves -DOBJ=${viewer_out}/viewer_grid_curves.obj
      "-DARGS=--method|lscm|--cuts|${viewer_curves}|--frames|2"
      "-DEXPECT_OUTPUT=curve 0 [(]curve 0[)]: closed, 0 picks, jagged [0-9]+ points, cut as loaded.*cut along 1 curve[(]s[)] into 2 piece[(]s[)]: [1-9][0-9]* seam edges, all open.*sidebar overflow 0 px")
    set_tests_properties(viewer.cuts_flag_cuts_along_the_saved_curves_under_xvfb PROPERTIES FIXTURES_REQUIRED viewer_curves)
    viewer_test(cuts_flag_on_a_surface_fails_with_one_line
      "-DARGS=--surface|sphere|--cuts|${PROJECT_SOURCE_DIR}/tests/golden/README.md|--frames|2" -DEXPECT_FAIL=ON)
    viewer_test(cuts_flag_with_a_missing_file_fails_with_one_line
      "-DARGS=${viewer_closed_obj}|--cuts|${viewer_out}/no_such_curves.json|--frames|2" -DEXPECT_FAIL=ON)
    viewer_test(export_gltf_reopens "-DARGS=--surface|hemisphere|--frames|2|--export|${viewer_out}/viewer_export.gltf"
      -DEXPECT_OUTPUT=viewer_export.gltf -DREOPEN=${viewer_out}/viewer_export.gltf)
    # The pattern in the viewer (issue 15, part 4): the pattern view shows the pieces laid out for a
    # seam allowance with their grain lines (blue 0D40BF) and notches (red D91A1A); the files the
    # viewer writes are the command line's (viewer_pattern_files_test.py).
    viewer_test(pattern_view_draws_grain_lines_and_notches -DOUT=${viewer_out}/viewer_pattern_marks.png
      "-DARGS=--surface|shoe-last|--method|relax|--view|pattern|--seam-allowance|6|--notch-spacing|30|--size|1000x600|--hide-panels"
      "-DCHECK_ARGS=16|--colour|0D40BF|0.0005|--colour|D91A1A|0.0002"
      "-DEXPECT_OUTPUT=relax: [0-9]+ pieces")
    viewer_test(sidebar_fits_with_the_pattern_panel
      "-DARGS=--surface|shoe-last|--method|relax|--view|pattern|--sheet-width|500|--frames|3"
      "-DEXPECT_OUTPUT=sidebar overflow 0 px")
    find_program(UNFURL_VIEWER_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
    if(UNFURL_VIEWER_PYTHON AND TARGET unfurl)
      add_test(NAME viewer.pattern_files_equal_the_cli_under_xvfb
        COMMAND ${UNFURL_VIEWER_PYTHON} ${PROJECT_SOURCE_DIR}/tests/viewer/viewer_pattern_files_test.py ${XVFB_RUN}
          $<TARGET_FILE:unfurl-viewer> $<TARGET_FILE:unfurl> ${viewer_out}/pattern_files)
      set_tests_properties(viewer.pattern_files_equal_the_cli_under_xvfb PROPERTIES LABELS viewer TIMEOUT 600)
    endif()
    viewer_test(missing_mesh_file_fails_with_one_line "-DARGS=${viewer_out}/no_such_mesh.obj|--frames|2" -DEXPECT_FAIL=ON)
    viewer_test(malformed_mesh_file_fails_with_one_line "-DARGS=${viewer_bad_obj}|--frames|2" -DEXPECT_FAIL=ON)
    # The same point as click_at_300_300_without_panels_picks, over the sidebar: no pick.
    viewer_test(click_in_sidebar_picks_nothing "-DARGS=--surface|sphere|--no-auto|--click|300,300|--size|1000x600|--frames|5"
      -DEXPECT_FAIL=ON)
    viewer_test(bad_flag_fails_with_one_line "-DARGS=--surface|teapot" -DEXPECT_FAIL=ON)
    # A method named on the command line that refuses the mesh: exit 1 with its reason, not a
    # projection shown in its place (scripted or not).
    # (lscm refused this closed mesh until it got automatic pieces; revolution needs a surface of revolution.)
    viewer_test(refused_method_fails_with_one_line "-DARGS=${viewer_closed_obj}|--method|revolution|--frames|2" -DEXPECT_FAIL=ON)
    viewer_test(refused_method_fails_interactively "-DARGS=${viewer_closed_obj}|--method|revolution" -DEXPECT_FAIL=ON)
    # The method's registry options on the viewer's command line, as `unfurl flatten` takes them: the
    # paper's centroid rule diverges on the shoe last and the viewer says so; an option the method
    # does not take is refused in one line.
    viewer_test(registry_option_reaches_the_method
      "-DARGS=--surface|shoe-last|--grid|81x41|--method|relax|--relaxation|centroid|--frames|2"
      "-DEXPECT_OUTPUT=problem: piece [0-9]+: relaxation diverged")
    # At the default window size nothing in the sidebar reaches past its edge (the viewer measures
    # the widest item of the frame), with the piece table and the relaxation's options open.
    viewer_test(sidebar_fits_with_relax_pieces "-DARGS=--surface|shoe-last|--method|relax|--frames|3"
      "-DEXPECT_OUTPUT=sidebar overflow 0 px")
    viewer_test(sidebar_fits_with_pattern_heat "-DARGS=--surface|sphere|--view|pattern|--heat|conformal|--frames|3"
      "-DEXPECT_OUTPUT=sidebar overflow 0 px")
    viewer_test(sidebar_fits_with_a_mesh_file "-DARGS=${viewer_closed_obj}|--method|lscm|--frames|3"
      "-DEXPECT_OUTPUT=sidebar overflow 0 px")
    # The formula box (issue 16): typed key by key, it re-samples whenever the text makes a surface
    # (the hyperbolic paraboloid of the gallery, 49 x 49: 4608 triangles at the end); a fault is shown
    # with its column and the surface stays; the sidebar fits either way.
    viewer_test(formula_box_resamples_as_typed
      "-DARGS=--surface|${PROJECT_SOURCE_DIR}/docs/gallery/helicoid.surface|--type-formula|${PROJECT_SOURCE_DIR}/docs/gallery/hyperbolic_paraboloid.surface|--frames|3"
      "-DEXPECT_OUTPUT=typed [0-9]+ keys: [1-9][0-9]* re-sampled; formula ok.*result: geodesic: [0-9]+ pieces, 4608 triangles.*sidebar overflow 0 px")
    set(viewer_bad_formula ${viewer_out}/viewer_bad_formula.surface)
    file(WRITE ${viewer_bad_formula} "x = u\ny = v\nz = cos(u\ndomain = 0:1, 0:1\n")
    viewer_test(formula_box_shows_the_fault_and_keeps_the_surface
      "-DARGS=--surface|${PROJECT_SOURCE_DIR}/docs/gallery/helicoid.surface|--type-formula|${viewer_bad_formula}|--frames|3"
      "-DEXPECT_OUTPUT=formula error: formula:3: z = cos[(]u: column 10: expected '[)]'.*final: geodesic: 5 pieces, 3840 triangles.*sidebar overflow 0 px")
    viewer_test(formula_with_a_fault_fails_with_one_line "-DARGS=--surface|x = cos(u|--frames|2" -DEXPECT_FAIL=ON)
    viewer_test(registry_option_of_another_method_fails_with_one_line
      "-DARGS=--surface|cone|--method|geodesic|--relaxation|centroid|--frames|2" -DEXPECT_FAIL=ON)
    viewer_test(missing_texture_image_fails_with_one_line "-DARGS=--texture|${viewer_out}/no_such_image.png|--frames|2"
      -DEXPECT_FAIL=ON)
    # High DPI: Xft.dpi 192 gives content scale 2, so the sidebar is 2 x 360 window units wide.
    find_program(XRDB xrdb)
    if(XRDB)
      viewer_test(high_dpi_doubles_the_sidebar -DDPI=192 -DOUT=${viewer_out}/viewer_high_dpi.png
        "-DARGS=--surface|cone|--size|1600x900" "-DCHECK_ARGS=16|--textured-halves|--sidebar"
        "-DEXPECT_OUTPUT=scene region 720,0 880x900")
    else()
      message(STATUS "xrdb not found (setup.sh installs it): the high-DPI viewer test is not registered")
    endif()
    # Real X events (xdotool, installed by setup.sh): hover and a quick click pick, a drag orbits,
    # Ctrl+Q closes.
    find_program(XDOTOOL xdotool)
    if(XDOTOOL)
      add_test(NAME viewer.real_mouse_and_keyboard_under_xvfb
        COMMAND ${XVFB_RUN} -a -f ${viewer_out}/real_input.xauth -s "-screen 0 1280x800x24"
          ${CMAKE_CURRENT_SOURCE_DIR}/viewer_real_input.sh $<TARGET_FILE:unfurl-viewer> ${viewer_out})
      set_tests_properties(viewer.real_mouse_and_keyboard_under_xvfb PROPERTIES LABELS viewer TIMEOUT 300)
      # The curve tool with real clicks and keys (Backspace undoes, C closes), on the curve tests' grid.
      add_test(NAME viewer.curve_tool_real_clicks_and_keys_under_xvfb
        COMMAND ${XVFB_RUN} -a -f ${viewer_out}/curve_input.xauth -s "-screen 0 1280x800x24"
          ${CMAKE_CURRENT_SOURCE_DIR}/viewer_curve_input.sh $<TARGET_FILE:unfurl-viewer>
          ${viewer_out}/viewer_grid_curves.obj ${viewer_out})
      set_tests_properties(viewer.curve_tool_real_clicks_and_keys_under_xvfb PROPERTIES LABELS viewer TIMEOUT 300
        FIXTURES_REQUIRED viewer_curves)
    else()
      message(STATUS "xdotool not found (setup.sh installs it): the real-input viewer test is not registered")
    endif()
  else()
    message(STATUS "xvfb-run not found: the viewer screenshot tests are not registered")
  endif()
endif()
