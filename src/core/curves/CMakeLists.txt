target_sources(unfurl_core PRIVATE
  curve_local_geometry.cpp
  curve_turning.cpp
  cut_along_curves.cpp
  draw_surface_curve.cpp
  isoline_curves.cpp
  polyline_distance.cpp
  ray_pick.cpp
  smooth_surface_curve.cpp
  stretch_fixpoint.cpp
  surface_curve.cpp
  surface_distance.cpp
  surface_projection.cpp
  triangle_grid.cpp)
