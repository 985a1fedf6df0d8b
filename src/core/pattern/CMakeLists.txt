# unfurl_pattern: sewing patterns from flattenings (outlines, seams, notches, allowance, nesting) and
# their SVG, PDF (cairo) and DXF writers. No GL. Clipper (libpolyclipping) offsets and intersects.
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(unfurl_pattern STATIC
  piece_outline.cpp pattern_seams.cpp seam_notches.cpp clipper_paths.cpp seam_allowance.cpp grain_line.cpp
  pattern.cpp draw_pattern.cpp pattern_svg.cpp pattern_pdf.cpp pattern_dxf.cpp nest_pieces.cpp allowance_layout.cpp
  pattern_layout.cpp pattern_file.cpp pattern_marks.cpp seam_tolerance.cpp overlapping_regions.cpp)
target_link_libraries(unfurl_pattern PUBLIC unfurl_core PRIVATE PkgConfig::POLYCLIPPING PkgConfig::CAIRO)
target_include_directories(unfurl_pattern PUBLIC ${POLYCLIPPING_INCLUDE_DIRS})
target_compile_options(unfurl_pattern PRIVATE ${UNFURL_WARNINGS})
