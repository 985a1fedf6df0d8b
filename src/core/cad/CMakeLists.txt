# unfurl_cad: CAD faces (STEP, IGES) through Open CASCADE, a library of its own so that unfurl_core
# keeps no heavy dependency. Built when UNFURL_CAD is on (the default when Open CASCADE is found).
add_library(unfurl_cad STATIC
  occt_surface.cpp
  bspline_from_occt.cpp
  read_cad_model.cpp
  face_grid.cpp
  face_mesh.cpp
  join_faces.cpp
  clip_to_trim.cpp
  locate_on_charts.cpp
  flatten_cad.cpp)
target_link_libraries(unfurl_cad PUBLIC unfurl_core)
target_include_directories(unfurl_cad SYSTEM PUBLIC ${OpenCASCADE_INCLUDE_DIR})
foreach(lib ${UNFURL_OCCT_LIBS})
  target_link_libraries(unfurl_cad PUBLIC ${UNFURL_OCCT_${lib}})
endforeach()
target_compile_options(unfurl_cad PRIVATE ${UNFURL_WARNINGS})
target_compile_definitions(unfurl_cad PUBLIC UNFURL_HAVE_CAD=1)
