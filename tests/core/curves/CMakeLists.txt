target_sources(unfurl_tests PRIVATE
  curve_meshes.cpp
  curve_turning_test.cpp
  cut_along_curves_test.cpp
  draw_surface_curve_test.cpp
  isoline_curves_test.cpp
  polyline_distance_test.cpp
  ray_pick_test.cpp
  smooth_surface_curve_test.cpp
  stretch_fixpoint_test.cpp
  surface_curve_test.cpp
  surface_projection_test.cpp)
